#pragma once
// Shadow map pass (paper section 3): the shadow casters seen from the light
// centre through the frustum of core/light_frustum.h.
//   inputs:  scene instances with cast_shadow, LightParams (bound UBO)
//   outputs: shadow map (R32F linear depth z_s to the light plane; cleared
//            to +infinity where nothing is seen)
// The nearest caster per texel is kept by blending with GL_MIN on z_s
// itself, not by a depth buffer: the map then holds the least z_s exactly
// (a depth test orders fragments by their perspective window depth, whose
// float steps are coarser far from the light), and no depth buffer is
// cleared, tested or allocated (on llvmpipe a 2048^2 map's pass took 25%
// less time, and its first frame 16 MB less to zero).
#include "core/scene.h"
#include "gl/handles.h"
#include "render/gpu_scene.h"

namespace assm::render {

class ShadowMapPass {
 public:
  ShadowMapPass();
  void execute(const Scene& scene, const GpuScene& gpu, int resolution);
  // A map rasterised elsewhere (cpu/map_raster.h), resolution^2 texels from
  // the bottom row, as the map.
  void upload(const std::vector<float>& depth, int resolution);
  const gl::Texture2D& shadow_map() const { return depth_linear_; }

 private:
  void resize(int resolution);
  gl::Program program_;
  GLint u_model_;
  gl::Framebuffer fbo_;
  gl::Texture2D depth_linear_;
};

}  // namespace assm::render
