#pragma once
// The render settings, each declared once in render/settings.def: its
// field, default, range, unit, the paper's section and tooltip. From that
// one declaration come the RenderSettings struct, validate(), the Python
// keywords, their docstring and stats (python/bind_context.cpp) and the
// Blender properties and panels (the add-on reads settings_schema()).
#include "core/radial_integration.h"
#include "shaders/gpu_types.h"

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>

namespace assm::render {

enum class Method : uint32_t {
  None = ASSM_METHOD_NONE,
  Hard = ASSM_METHOD_HARD,
  Ssm = ASSM_METHOD_SSM,             // the paper's visibility at the finest level
  Gbp06 = ASSM_METHOD_GBP06,         // Guennebaud et al. 2006 back-projection
  Pcss = ASSM_METHOD_PCSS,           // Fernando 2005
  Reference = ASSM_METHOD_REFERENCE,  // many hard shadow maps over the light
  Adaptive = ASSM_METHOD_ADAPTIVE     // SSM with section 5's light- and screen-space multi-resolution
};

// Where the per-pixel stages run (`device`), and where the G-buffer and
// the shadow maps are rasterised (`raster_device`). CPU runs every
// per-pixel stage on the CPU's cores (native/cpu), GPU runs them as compute
// shaders; both read the same rasterised images, GL's or the cores'. AUTO
// picks CPU where the GL renderer is a software rasteriser
// (driver_workarounds.h).
enum class Backend : uint32_t { Auto = 0, Gpu = 1, Cpu = 2 };

// One value of an enumerated setting (or an allowed value of an integer
// one): the Python name, the UI's label and its tooltip.
struct EnumItem {
  int value;
  std::string_view name, label, tip;
};

// Items in the order Blender stores them (an EnumProperty saves the index),
// so only ever append.
inline constexpr EnumItem kMethodItems[] = {
    {ASSM_METHOD_NONE, "NONE", "No Shadows", "Unshadowed direct light: the exact irradiance of every light"},
    {ASSM_METHOD_HARD, "HARD", "Hard Shadows", "One shadow map per light, tested from the light centre (paper section 3)"},
    {ASSM_METHOD_SSM, "SSM", "Soft Shadow Mapping",
     "The paper's visibility (sections 3-4): contour edges of the occluders back-projected and radially "
     "integrated, at the finest shadow-map level"},
    {ASSM_METHOD_GBP06, "GBP06", "Back-Projection (GBP06)",
     "Guennebaud et al. 2006: every occluding sample back-projected with gap filling; the baseline that "
     "overestimates shadows"},
    {ASSM_METHOD_PCSS, "PCSS", "PCSS", "Percentage-closer soft shadows (Fernando 2005): blocker search, penumbra estimate, PCF"},
    {ASSM_METHOD_ADAPTIVE, "ADAPTIVE", "Adaptive",
     "The paper's full method: SSM with the light-space multi-resolution of section 5.1 (coarser HSM levels "
     "keep the kernel near Kernel Threshold texels, blended across level changes) and the screen-space "
     "selection of section 5.2 (fewer pixels computed in wide penumbrae, the rest reconstructed by pull-push)"},
    {ASSM_METHOD_REFERENCE, "REFERENCE", "Reference",
     "Ground truth: one hard shadow map per stratified point on the light (Light Samples), as in the "
     "paper's figure 1; slow"},
};

inline constexpr EnumItem kIntegralItems[] = {
    {int(Integral::Weighted), "WEIGHTED", "Irradiance",
     "Each back-projected edge adds its term of Lambert's form factor: visibility times unshadowed light is "
     "exact, as Cycles computes it (section 4.2)"},
    {int(Integral::Area), "AREA", "Light Area",
     "The paper's plain area: visibility is the unoccluded fraction of the light's area"},
};

inline constexpr EnumItem kBackendItems[] = {
    {int(Backend::Auto), "AUTO", "Automatic",
     "The CPU where OpenGL is a software rasteriser (Mesa llvmpipe: render farms, containers, machines "
     "without a GPU driver), else the GPU"},
    {int(Backend::Gpu), "GPU", "GPU", "Every per-pixel stage as OpenGL compute shaders"},
    {int(Backend::Cpu), "CPU", "CPU",
     "Every per-pixel stage on all render threads of the CPU (the G-buffer and shadow maps too, where "
     "Raster Device picks the CPU)"},
};

inline constexpr EnumItem kRasterDeviceItems[] = {
    {int(Backend::Auto), "AUTO", "Automatic",
     "The CPU where OpenGL is a software rasteriser (Mesa llvmpipe, whose rasterisation neither scales with "
     "its threads nor comes without a copy), else the GPU"},
    {int(Backend::Gpu), "GPU", "GPU", "OpenGL rasterises the G-buffer and each shadow map; the CPU backend reads "
     "them back"},
    {int(Backend::Cpu), "CPU", "CPU",
     "Every render thread of the CPU rasterises the G-buffer and each shadow map; the GPU backend uploads them"},
};

inline constexpr EnumItem kLightSplitItems[] = {
    {0, "0", "Automatic",
     "Split where a light is large against its distance to the nearest occluder (each part at most 1 radian "
     "seen from it, up to 3x3)"},
    {1, "1", "Off", "One shadow map per light"},
    {2, "2", "2x2", "Four parts per light"},
    {3, "3", "3x3", "Nine parts per light"},
    {4, "4", "4x4", "Sixteen parts per light"},
};

inline constexpr EnumItem kPatternItems[] = {
    {2, "2", "2x2", "At most 1 pixel in 4 skipped"},
    {4, "4", "4x4", "Down to 1 pixel in 16 (the paper's)"},
    {8, "8", "8x8", "Down to 1 pixel in 64"},
    {16, "16", "16x16", "Down to 1 pixel in 256"},
};

// What settings.def says of a setting besides its field, type and default.
struct SettingInfo {
  std::string_view name;   // the Python keyword
  std::string_view label;  // its name in the UI
  std::string_view tip;    // the tooltip (the docstring's text)
  double min = 0.0, max = 0.0;            // the valid range, inclusive (int, float)
  double soft_min = 0.0, soft_max = 0.0;  // the UI slider's range; 0: the valid range's end
  std::span<const EnumItem> items = {};   // an enum's values, or an int's allowed values
  std::string_view unit = {};             // "texels", "pixels" or none
  std::string_view section = {};          // the paper's section, e.g. "5.1"
  std::string_view panel = {};            // the UI group ("" the main one); "-" not a Blender property
  std::string_view methods = {};          // the methods it applies to, space-separated ("" every one)
  std::string_view blender = {};          // the Blender property's name, where it is not `name`
  bool header = false;                    // a Bool drawn in its panel's header, switching the panel
};

struct RenderSettings {
#define ASSM_SETTING(type, field, value, ...) type field = value;
#include "render/settings.def"
#undef ASSM_SETTING
  // Requests of the C++ tests, not user settings.
  int capture_light = -1;           // keep this light's shadow map and parameters
  bool want_penumbra_list = false;  // the pixels the visibility pass ran on
};

// f(field, info) for every setting of settings.def, in its order.
template <class Settings, class F>
  requires std::is_same_v<std::remove_const_t<Settings>, RenderSettings>
void for_each_setting(Settings& s, F&& f) {
#define ASSM_SETTING(type, field, value, ...) f(s.field, SettingInfo{__VA_ARGS__});
#include "render/settings.def"
#undef ASSM_SETTING
}

// std::invalid_argument naming the first setting outside its range or
// allowed values (GL's own limits are the renderer's to check).
void validate(const RenderSettings& s);

// An enumerated setting's value from its name, or std::invalid_argument
// naming the setting and its values.
int item_value(const SettingInfo& info, std::string_view name);
std::string_view item_name(std::span<const EnumItem> items, int value);  // "?" when none
std::string format_number(double v);  // as messages and docs print ranges (%g)

// "NONE", "HARD", "SSM", "GBP06", "PCSS", "REFERENCE", "ADAPTIVE"
Method method_from_string(const std::string& s);
std::string to_string(Method m);
Integral integral_from_string(const std::string& s);  // "AREA", "WEIGHTED"
Backend backend_from_string(const std::string& s);    // "AUTO", "GPU", "CPU"
std::string to_string(Backend b);

}  // namespace assm::render
