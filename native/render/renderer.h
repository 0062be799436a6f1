#pragma once
// The frame: G-buffer, then per light shadow map -> visibility -> shading,
// then read-back. Lives on the render thread (see render/device.h).
#include "core/scene.h"
#include "render/gbuffer_pass.h"
#include "render/gpu_scene.h"
#include "render/hard_visibility_pass.h"
#include "render/shade_pass.h"
#include "render/shadow_map_pass.h"
#include "render/stage_timers.h"

#include <map>
#include <string>
#include <vector>

namespace assm::render {

enum class Method : uint32_t { None = 0, Hard = 1 };

Method method_from_string(const std::string& s);  // "NONE", "HARD"
std::string to_string(Method m);

struct RenderSettings {
  Method method = Method::Hard;
  int shadow_map_size = 2048;  // texels per side
  float bias_scale = 1.0f;     // slope-scaled bias, in shadow-map texels
  bool want_depth = false;
  bool want_normal = false;
};

// Arrays are row-major with row 0 at the top of the image.
struct RenderResult {
  uint32_t width = 0, height = 0;
  std::vector<float> combined;    // H x W x 4 (rgb radiance, alpha coverage)
  std::vector<float> visibility;  // H x W (irradiance-weighted, 1 where unlit)
  std::vector<float> depth;       // H x W camera-space depth (1e10 background), on request
  std::vector<float> normal;      // H x W x 3 world normals, on request
  std::map<std::string, double> gpu_ms;    // per stage, from timer queries
  std::map<std::string, double> stage_ms;  // per stage, wall time up to glFinish
  std::map<std::string, double> counters;  // pixels, triangles, uploads, ...
  std::vector<std::string> warnings;
};

class Renderer {
 public:
  Renderer();
  RenderResult render(const Scene& scene, const Camera& camera, const RenderSettings& settings);

 private:
  void check_limits(const Camera& camera, const RenderSettings& settings) const;
  GpuScene gpu_scene_;
  GBufferPass gbuffer_;
  ShadowMapPass shadow_map_;
  HardVisibilityPass hard_visibility_;
  ShadePass shade_;
  StageTimers timers_;
  gl::Buffer frame_ubo_, light_ubo_;
  gl::Texture2D no_shadow_map_;  // bound when a light has no shadow map
  GLint max_texture_size_ = 0, max_fb_width_ = 0, max_fb_height_ = 0;
};

}  // namespace assm::render
