#include "render/shadow_map_pass.h"

#include "gl/program.h"

#include <limits>

namespace assm::render {

ShadowMapPass::ShadowMapPass()
    : program_(gl::make_graphics_program("shadow_map.vert", "shadow_map.frag")) {
  u_model_ = glGetUniformLocation(program_.id(), "u_model");
}

void ShadowMapPass::resize(int resolution) {
  if (depth_linear_ && depth_linear_.width() == resolution) return;
  depth_linear_ = gl::Texture2D(GL_R32F, resolution, resolution);
  fbo_ = gl::Framebuffer::create();
  glNamedFramebufferTexture(fbo_.id(), GL_COLOR_ATTACHMENT0, depth_linear_.id(), 0);
  glNamedFramebufferDrawBuffer(fbo_.id(), GL_COLOR_ATTACHMENT0);
}

void ShadowMapPass::upload(const std::vector<float>& depth, int resolution) {
  resize(resolution);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTextureSubImage2D(depth_linear_.id(), 0, 0, 0, resolution, resolution, GL_RED, GL_FLOAT, depth.data());
}

void ShadowMapPass::execute(const Scene& scene, const GpuScene& gpu, int resolution) {
  resize(resolution);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
  glViewport(0, 0, resolution, resolution);
  const float far = std::numeric_limits<float>::infinity();
  glClearNamedFramebufferfv(fbo_.id(), GL_COLOR, 0, &far);
  glDisable(GL_DEPTH_TEST);  // the nearest caster by GL_MIN on z_s (shadow_map_pass.h)
  glEnable(GL_BLEND);
  glBlendEquation(GL_MIN);
  glDisable(GL_CULL_FACE);  // open meshes (planes) cast shadows from both sides
  glUseProgram(program_.id());
  draw_instances(scene, gpu, program_.id(), [](const Instance& i) { return i.cast_shadow; },
                 u_model_, -1, -1);
  glDisable(GL_BLEND);
  glBlendEquation(GL_FUNC_ADD);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace assm::render
