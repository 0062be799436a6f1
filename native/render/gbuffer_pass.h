#pragma once
// Camera G-buffer pass.
//   inputs:  scene instances visible to the camera, FrameParams (bound UBO)
//   outputs: position (RGBA32F: world xyz, coverage), normal (RGBA16F: world
//            shading normal, facing the eye), facet (RGBA16F: the world
//            normal of the triangle's plane on the same side; the shading
//            normal itself where the two agree or the instance casts no
//            shadow), albedo (RGBA16F), depth (DEPTH32F)
#include "core/scene.h"
#include "gl/handles.h"
#include "render/gpu_scene.h"

namespace assm::render {

class GBufferPass {
 public:
  GBufferPass();
  void execute(const Scene& scene, const GpuScene& gpu, int width, int height);
  const gl::Texture2D& position() const { return position_; }
  const gl::Texture2D& normal() const { return normal_; }
  const gl::Texture2D& facet() const { return facet_; }
  const gl::Texture2D& albedo() const { return albedo_; }

 private:
  void resize(int width, int height);
  gl::Program program_;
  GLint u_model_, u_normal_matrix_, u_mirrored_, u_cast_shadow_, u_albedo_;
  gl::Framebuffer fbo_;
  gl::Texture2D position_, normal_, facet_, albedo_, depth_;
};

}  // namespace assm::render
