#pragma once
// Shadow map pass (paper section 3): the shadow casters seen from the light
// centre through the frustum of core/light_frustum.h.
//   inputs:  scene instances with cast_shadow, LightParams (bound UBO)
//   outputs: shadow map (R32F linear depth z_s to the light plane; cleared
//            to +infinity where nothing is seen)
#include "core/scene.h"
#include "gl/handles.h"
#include "render/gpu_scene.h"

namespace assm::render {

class ShadowMapPass {
 public:
  ShadowMapPass();
  void execute(const Scene& scene, const GpuScene& gpu, int resolution);
  const gl::Texture2D& shadow_map() const { return depth_linear_; }

 private:
  void resize(int resolution);
  gl::Program program_;
  GLint u_model_;
  gl::Framebuffer fbo_;
  gl::Texture2D depth_linear_, depth_;
};

}  // namespace assm::render
