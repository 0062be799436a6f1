#pragma once
// The frame: G-buffer, then per light shadow map -> visibility -> shading,
// then read-back. Lives on the render thread (see render/device.h).
#include "core/scene.h"
#include "core/soft_visibility.h"
#include "shaders/gpu_types.h"
#include "render/gbuffer_pass.h"
#include "render/gpu_scene.h"
#include "render/hard_visibility_pass.h"
#include "render/discontinuity_pass.h"
#include "render/hsm_pass.h"
#include "render/penumbra_selection_pass.h"
#include "render/pull_push_pass.h"
#include "render/surface_reconstruction_pass.h"
#include "render/receiver_window_pass.h"
#include "render/reference_pass.h"
#include "render/soft_visibility_pass.h"
#include "render/shade_pass.h"
#include "render/settings.h"
#include "render/shadow_map_pass.h"
#include "render/stage_timers.h"
#include "core/frame_control.h"
#include "render/driver_workarounds.h"
#include "cpu/frame.h"
#include "cpu/gbuffer_raster.h"
#include "cpu/map_raster.h"
#include "cpu/passes.h"
#include "cpu/tiles.h"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace assm::render {

// A light's shadow map and parameters, read back for the CPU reference.
struct CapturedLight {
  gpu::LightParams params{};
  std::vector<float> shadow_map;  // resolution^2, row 0 at the bottom
  int resolution = 0;

  // The CPU reference's view of it (core/soft_visibility.h).
  ShadowMapData shadow_map_data() const;
  // A receiver at world point p with world normal n, in light space, with
  // the depth bias the GPU passes use.
  Receiver receiver(const glm::vec3& p, const glm::vec3& n, const glm::vec3& facet = glm::vec3(0.0f)) const;
};

// The frame's uniforms for `camera` (size.zw, the light count and method,
// left 0).
gpu::FrameParams frame_params(const Camera& camera);

// Arrays are row-major with row 0 at the top of the image (at the bottom
// with RenderSettings::bottom_up).
struct RenderResult {
  uint32_t width = 0, height = 0;
  std::vector<float> combined;    // H x W x 4 (rgb radiance, alpha coverage)
  std::vector<float> visibility;  // H x W (irradiance-weighted, 1 where unlit)
  std::vector<float> depth;       // H x W camera-space depth (1e10 background), on request
  std::vector<float> normal;      // H x W x 3 world normals, on request
  std::vector<float> position;    // H x W x 3 world positions, on request
  std::vector<float> debug;       // H x W x 4 of the first soft-shadowed light, on request
  std::vector<std::string> light_names;          // per scene light, in order
  std::vector<std::vector<float>> light_visibility;  // per light H x W (1 where unlit or unshadowed)
  // Its packed pixels and dense blocks (x | y << 16, GL rows), on request.
  std::vector<uint32_t> packed_pixels, dense_blocks;
  CapturedLight captured;
  std::map<std::string, double> gpu_ms;    // per stage, from timer queries
  std::map<std::string, double> stage_ms;  // per stage, wall time up to glFinish (with stage_times)
  std::map<std::string, double> counters;  // pixels, triangles, uploads, ...
  std::vector<std::string> warnings;
  Backend backend = Backend::Gpu;      // the one that ran (AUTO resolved)
  Backend raster_backend = Backend::Gpu;  // where the G-buffer and maps were rasterised (raster_device resolved)
};

struct PartPlan;  // renderer_frame.h

class Renderer {
 public:
  Renderer();
  // `token` cancels the frame (Cancelled is thrown) and takes its progress.
  RenderResult render(const Scene& scene, const Camera& camera, const RenderSettings& settings,
                      FrameToken token = FrameToken());
  // Whether GL is a software rasteriser (llvmpipe, softpipe, swrast).
  bool software_gl() const { return software_gl_; }
  // The driver workarounds of the GPU passes (render/driver_workarounds.h).
  void set_workarounds(const DriverWorkarounds& w) {
    workarounds_ = w;
    timers_.set_queries(!w.no_timer_queries);
    soft_visibility_.set_loop_budget(w.loop_budget);
  }
  const DriverWorkarounds& workarounds() const { return workarounds_; }

 private:
  struct Frame;
  struct Part;

  // The frame's stages, in order (render() calls them). Each reads and
  // writes the Frame and the passes' buffers named in its comment.
  void begin_frame(Frame& f);    // settings resolved: backend, map size, method kind
  void upload_scene(Frame& f);   // scene -> gpu_scene_
  void gbuffer(Frame& f);        // scene -> G-buffer (GL's and/or g_), section 5.2's discontinuity buffer
  void light(Frame& f, size_t li);  // one light: its parts' visibility and shading, its Visibility pass
  void finish(Frame& f);         // shading sums and G-buffer -> RenderResult

  // Section 8: the parts of light li (the light itself unless it splits).
  std::vector<Light> light_parts(Frame& f, const Light& light);
  // A split light's own shading sums: cleared, and on the CPU the whole
  // light's unshadowed shading added (cpu::shade_occlusion takes parts away).
  void begin_split(Frame& f, const Light& light);
  // The part's visibility -> shade sums (and the split light's own).
  void compose(Frame& f, const gpu::LightParams& shading, bool split);
  // The light's Visibility pass, from its part or its split sums.
  void light_visibility(Frame& f, bool split);

  // One light part's visibility: one technique per kind of part and
  // backend (kTechniques in renderer_light.cpp). Each leaves the part's
  // visibility in its backend's v-buffer (v_gl_ or v_cpu_.v) and returns
  // the part's shading parameters. A new method adds a technique, not a
  // flag here.
  using Technique = gpu::LightParams (Renderer::*)(Frame& f, const Part& part);
  gpu::LightParams unshadowed_gpu(Frame& f, const Part& part);
  gpu::LightParams unshadowed_cpu(Frame& f, const Part& part);
  gpu::LightParams hard_gpu(Frame& f, const Part& part);
  gpu::LightParams hard_cpu(Frame& f, const Part& part);
  gpu::LightParams soft_gpu(Frame& f, const Part& part);
  gpu::LightParams soft_cpu(Frame& f, const Part& part);
  gpu::LightParams reference(Frame& f, const Part& part);
  gpu::LightParams reference_cpu(Frame& f, const Part& part);

  // Per view of a part: its LightParams (also in the light UBO), its shadow
  // map rasterised, then per_map(params, map, view index); the first map of
  // capture_light kept for tests.
  template <class PerMap>
  gpu::LightParams for_each_map(Frame& f, const Part& part, int map_size, PerMap&& per_map);
  // The shadow map of view lp: GL's, or on the cores where they take it
  // (Frame::raster_on_cores: then straight into the CPU backend's map).
  void shadow_map(Frame& f, const gpu::LightParams& lp, int map_size);
  // The CPU backend's copy of the map just rasterised (GL's read back, or
  // the cores' as it is).
  void read_map(Frame& f, const gpu::LightParams& lp, int map_size);
  void set_map_view(const gpu::LightParams& lp, int map_size);  // the map's resolution and projection

  std::vector<ShadowFrustum> part_views(Frame& f, const Light& light, const PartPlan& plan);
  // The part's LightParams for one view, also written to the light UBO
  // (the GL passes, the shadow-map pass included, read it there).
  gpu::LightParams part_params(const Frame& f, const Part& part, const ShadowFrustum& view);
  ReceiverWindow receiver_window(const Frame& f, const ShadowFrustum& view);
  void read_gbuffer(const Frame& f);
  void read_half_texture(const gl::Texture2D& t, std::vector<glm::vec4>& out, const FrameToken& token);
  const cpu::TileRunner& runner(int threads);

  void check_limits(const Camera& camera, const RenderSettings& settings) const;
  GpuScene gpu_scene_;
  GBufferPass gbuffer_;
  ShadowMapPass shadow_map_;
  HardVisibilityPass hard_visibility_;
  HsmPass hsm_;
  DiscontinuityPass discontinuity_;
  ReceiverWindowPass receiver_window_;
  PenumbraSelectionPass selection_;
  PenumbraList penumbra_list_;
  VisibilityBuffers soft_buffers_;
  SoftVisibilityPass soft_visibility_;
  SurfaceReconstructionPass surface_reconstruction_;
  PullPushPass pull_push_;
  std::unique_ptr<ReferencePass> reference_;  // built on first use
  ShadePass shade_;
  ShadePass light_shade_;  // one split light's parts, for its Visibility pass
  StageTimers timers_;
  gl::Buffer frame_ubo_, light_ubo_;
  gl::Texture2D no_shadow_map_;  // bound when a light has no shadow map
  gl::Texture2D no_discontinuity_;  // bound when section 5.2 is off
  GLint max_texture_size_ = 0, max_fb_width_ = 0, max_fb_height_ = 0;
  bool software_gl_ = false;
  DriverWorkarounds workarounds_;
  gpu::FrameParams frame_params_{};
  const gl::Texture2D* v_gl_ = nullptr;  // the GPU part's v-buffer
  // The CPU backend's frame: the read-back G-buffer, one map's hierarchy,
  // one part's v-buffer, the shading sums.
  std::unique_ptr<cpu::TileRunner> runner_;
  cpu::GBuffer g_;
  cpu::GBufferRaster gbuffer_cpu_;
  cpu::ShadowMapRaster map_raster_;
  std::vector<std::uint16_t> half_texels_;  // a half-float target read back raw
  cpu::ShadowMapHierarchy map_;
  cpu::VBuffer v_cpu_;
  std::vector<glm::vec2> reference_sums_;   // REFERENCE: (w x visible, w) per pixel
  cpu::ShadeBuffers shade_cpu_, light_shade_cpu_;
  cpu::DiscontinuityPass discontinuity_cpu_;
  cpu::SurfaceReconstructionPass surface_reconstruction_cpu_;
  cpu::PullPushPass pull_push_cpu_;
};

}  // namespace assm::render
