#pragma once
// The state of one frame that the renderer's stages share (renderer.cpp,
// renderer_light.cpp, and the techniques of renderer_gpu.cpp and
// renderer_cpu.cpp): settings resolved once per frame.
#include "core/large_buffer.h"
#include "render/renderer.h"
#include "render/stage_timers.h"

#include <cstdio>
#include <stdexcept>
#include <string>

namespace assm::render {

struct Renderer::Frame {
  Frame(const Scene& sc, const Camera& cam, const RenderSettings& st, RenderResult& res, FrameToken& tok)
      : scene(sc), camera(cam), s(st), r(res), token(tok) {}
  const Scene& scene;
  const Camera& camera;
  const RenderSettings& s;
  RenderResult& r;
  FrameToken& token;
  int w = 0, h = 0;
  bool cpu = false;              // the CPU backend runs the per-pixel stages
  bool raster_on_cores = false;  // the cores rasterise the G-buffer and every map (raster_device)
  bool soft = false;             // a soft method (SSM, GBP06, PCSS, ADAPTIVE)
  bool screen_adaptive = false;  // section 5.2 on
  int map_size = 0;              // soft maps: a power of two for the HSM
  Bounds bounds;
  const gl::Texture2D* discontinuity = nullptr;  // GPU: section 5.2's buffer, or the empty one
  const std::vector<uint8_t>* discontinuity_cpu = nullptr;  // CPU: section 5.2's buffer, null when off
  float part_scale = 1.0f;  // the light's width over its parts' (section 8): divides s_min
  bool parts_follow = false;  // more parts of the light come after this one (section 8)
  uint32_t shadow_maps = 0, fitted_maps = 0;
  double fit_ratio_sum = 0.0;
};

// What one light part needs, decided once for both backends.
struct PartPlan {
  bool shadowed = false;   // the method shadows and the light casts shadows
  bool reference = false;  // REFERENCE on an area light with a size
  bool soft = false;       // a soft method on a light with a size
  Method method = Method::None;
};

inline PartPlan plan_part(const RenderSettings& s, bool soft_method, const Light& light) {
  PartPlan p;
  p.shadowed = s.method != Method::None && light.cast_shadow;
  // Soft methods need a light with a size; a point, spot or sun light of
  // size 0 casts hard shadows with any method.
  const bool sized = has_soft_shadows(light);
  p.reference = s.method == Method::Reference && sized && light.type == LightType::Area;
  p.method = s.method == Method::Reference && !p.reference ? Method::Adaptive : s.method;
  p.soft = (soft_method || s.method == Method::Reference) && sized && !p.reference;
  return p;
}

// The kinds of light part, each with one visibility technique per backend.
enum class PartKind { Unshadowed, Hard, Soft, Reference };

// One light part as the techniques read it.
struct Renderer::Part {
  const Light& light;
  size_t li = 0;  // the scene light it is a part of
  PartPlan plan;
  std::vector<ShadowFrustum> views;  // one per shadow map; none: unshadowed
  PartKind kind() const {
    if (views.empty()) return PartKind::Unshadowed;
    if (plan.reference) return PartKind::Reference;
    return plan.soft ? PartKind::Soft : PartKind::Hard;
  }
};

inline void check_gl(const char* stage) {
  const GLenum e = glGetError();
  if (e == GL_OUT_OF_MEMORY) throw std::runtime_error(std::string("the GPU ran out of memory during ") + stage);
  if (e != GL_NO_ERROR) {
    char code[16];
    std::snprintf(code, sizeof(code), "0x%04X", unsigned(e));
    throw std::runtime_error(std::string("GL error ") + code + " during " + stage);
  }
}

// GL images start at the bottom row; results start at the top.
template <class T>
void flip_rows(std::vector<T>& data, size_t width, size_t height, size_t channels) {
  const size_t row = width * channels;
  for (size_t y = 0; y < height / 2; ++y)
    std::swap_ranges(data.begin() + long(y * row), data.begin() + long((y + 1) * row),
                     data.begin() + long((height - 1 - y) * row));
}

// A result image from GL's rows (bottom first) to the order the caller
// asked for (RenderSettings::bottom_up; by default top first).
template <class T>
void result_rows(const RenderSettings& s, std::vector<T>& data, int width, int height, size_t channels) {
  if (!s.bottom_up) flip_rows(data, size_t(width), size_t(height), channels);
}
// The result's row for GL's row y: where result_rows moves it.
inline int result_row(const RenderSettings& s, int y, int height) { return s.bottom_up ? y : height - 1 - y; }

template <class T>
void read_texture(const gl::Texture2D& t, GLenum format, int channels, std::vector<T>& out) {
  const size_t n = size_t(t.width()) * size_t(t.height()) * size_t(channels) * sizeof(float) / sizeof(T);
  reserve_large(out, n);
  out.resize(n);
  glGetTextureImage(t.id(), 0, format, GL_FLOAT, GLsizei(out.size() * sizeof(T)), out.data());
}

template <class PerMap>
gpu::LightParams Renderer::for_each_map(Frame& f, const Part& part, int map_size, PerMap&& per_map) {
  gpu::LightParams lp{};
  // One view per shadow map (six cube faces for a point light, a rim map
  // beside a fitted one), each shading the receivers it owns.
  for (size_t vi = 0; vi < part.views.size(); ++vi) {
    lp = part_params(f, part, part.views[vi]);
    shadow_map(f, lp, map_size);
    ++f.shadow_maps;
    f.token.check();
    per_map(lp, shadow_map_.shadow_map(), vi);
    if (int(part.li) == f.s.capture_light && vi == 0 && f.r.captured.resolution == 0) {
      f.r.captured.params = lp;
      f.r.captured.resolution = map_size;
      if (f.raster_on_cores) {
        f.r.captured.shadow_map = map_.map().depth;
      } else {
        read_texture(shadow_map_.shadow_map(), GL_RED, 1, f.r.captured.shadow_map);
      }
    }
    f.token.check();
  }
  return lp;
}

}  // namespace assm::render
