#pragma once
// Camera G-buffer pass.
//   inputs:  scene instances visible to the camera, FrameParams (bound UBO)
//   outputs: position (RGBA32F: world xyz, coverage), normal (RGBA16F: world
//            shading normal, facing the eye), facet (RGBA16F: the world
//            normal of the triangle's plane on the same side; the shading
//            normal itself where the two agree or the instance casts no
//            shadow), albedo (RGBA16F), depth (DEPTH32F)
// or, uploaded from the cores' G-buffer (cpu/gbuffer_raster.h), the same
// targets as RGBA32F, holding what the CPU backend reads.
#include "core/scene.h"
#include "cpu/frame.h"
#include "gl/handles.h"
#include "render/gpu_scene.h"

namespace assm::render {

class GBufferPass {
 public:
  GBufferPass();
  void execute(const Scene& scene, const GpuScene& gpu, int width, int height);
  void upload(const cpu::GBuffer& g);
  const gl::Texture2D& position() const { return position_; }
  const gl::Texture2D& normal() const { return normal_; }
  const gl::Texture2D& facet() const { return facet_; }
  const gl::Texture2D& albedo() const { return albedo_; }

 private:
  void resize(int width, int height, bool uploaded);
  gl::Program program_;
  GLint u_model_, u_normal_matrix_, u_mirrored_, u_cast_shadow_, u_albedo_;
  gl::Framebuffer fbo_;
  gl::Texture2D position_, normal_, facet_, albedo_, depth_;
  bool uploaded_ = false;  // the targets are the cores' (32-bit), not GL's own
};

}  // namespace assm::render
