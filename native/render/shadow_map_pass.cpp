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
  depth_ = gl::Texture2D(GL_DEPTH_COMPONENT32F, resolution, resolution);
  fbo_ = gl::Framebuffer::create();
  glNamedFramebufferTexture(fbo_.id(), GL_COLOR_ATTACHMENT0, depth_linear_.id(), 0);
  glNamedFramebufferTexture(fbo_.id(), GL_DEPTH_ATTACHMENT, depth_.id(), 0);
  glNamedFramebufferDrawBuffer(fbo_.id(), GL_COLOR_ATTACHMENT0);
}

void ShadowMapPass::execute(const Scene& scene, const GpuScene& gpu, int resolution) {
  resize(resolution);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
  glViewport(0, 0, resolution, resolution);
  const float far = std::numeric_limits<float>::infinity();
  const float one = 1.0f;
  glClearNamedFramebufferfv(fbo_.id(), GL_COLOR, 0, &far);
  glClearNamedFramebufferfv(fbo_.id(), GL_DEPTH, 0, &one);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);  // open meshes (planes) cast shadows from both sides
  glUseProgram(program_.id());
  draw_instances(scene, gpu, program_.id(), [](const Instance& i) { return i.cast_shadow; },
                 u_model_, -1, -1);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace assm::render
