#pragma once
#include "core/frame_control.h"
// REFERENCE pass: ground truth from `samples` hard shadow maps rendered from
// stratified points on the light (the paper's figure 1: 1024), each weighted
// by its irradiance term (weighted integral) or equally (plain area).
//   inputs:  scene casters, G-buffer position and normal, the light
//   outputs: v-buffer (R32F)
#include "core/light_frustum.h"
#include "core/scene.h"
#include "gl/handles.h"
#include "render/gpu_scene.h"
#include "render/receiver_window_pass.h"
#include "render/shadow_map_pass.h"

#include <functional>

namespace assm::render {

struct ReferenceSettings {
  int samples = 1024;
  int shadow_map_size = 2048;
  float bias_scale = 1.0f;
  int integral = 1;  // ASSM_INTEGRAL_*
  bool fit_to_view = true;  // each sample's map fitted to the receivers (core/shadow_fit.h)
};

// Stratified (jittered grid) points on the light in its local frame, inside
// its shape; deterministic.
std::vector<glm::vec2> light_sample_points(const Light& light, int count);

// One light sample: the light moved to point q of its plane (the same
// orientation), and its hard maps' views: the scene-fitted map, fitted to
// the receivers alone (`window` gives them in a view) where fit_to_view,
// and a rim map where they lie beyond one map (add_rim_view). No views
// where the sample's map cannot be fitted. Both backends' REFERENCE.
struct ReferenceSample {
  Light light;
  std::vector<ShadowFrustum> views;
};
ReferenceSample reference_sample(const Light& light, glm::vec2 q, const Bounds& bounds, const Scene& scene,
                                 bool fit_to_view, const std::function<ReceiverWindow(const ShadowFrustum&)>& window);

// A sample's map for view lp (its LightParams, also in the light UBO),
// size^2 texels, where another rasteriser draws it (the cores', uploaded:
// cpu/map_raster.h); empty: this pass's own GL map pass.
using ReferenceMapSource = std::function<const gl::Texture2D&(const gpu::LightParams& lp, int size)>;

class ReferencePass {
 public:
  ReferencePass();
  void execute(const Scene& scene, const GpuScene& gpu, const Light& light, const Bounds& bounds,
               const gl::Texture2D& position, const gl::Texture2D& normal, const gl::Texture2D& facet,
               GLuint light_ubo, const ReferenceSettings& settings, const FrameToken& token = FrameToken(),
               const ReferenceMapSource& maps = {});
  const gl::Texture2D& v_buffer() const { return v_buffer_; }

 private:
  gl::Program accumulate_, resolve_;
  ShadowMapPass shadow_map_;
  ReceiverWindowPass receiver_window_;
  gl::Texture2D accum_, v_buffer_;
};

}  // namespace assm::render
