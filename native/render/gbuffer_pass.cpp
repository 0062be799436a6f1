#include "render/gbuffer_pass.h"

#include "gl/program.h"

namespace assm::render {

GBufferPass::GBufferPass() : program_(gl::make_graphics_program("gbuffer.vert", "gbuffer.frag")) {
  u_model_ = glGetUniformLocation(program_.id(), "u_model");
  u_normal_matrix_ = glGetUniformLocation(program_.id(), "u_normal_matrix");
  u_mirrored_ = glGetUniformLocation(program_.id(), "u_mirrored");
  u_cast_shadow_ = glGetUniformLocation(program_.id(), "u_cast_shadow");
  u_albedo_ = glGetUniformLocation(program_.id(), "u_albedo");
}

void GBufferPass::resize(int width, int height, bool uploaded) {
  if (position_ && position_.width() == width && position_.height() == height && uploaded_ == uploaded) return;
  uploaded_ = uploaded;
  const GLenum small = uploaded ? GL_RGBA32F : GL_RGBA16F;
  position_ = gl::Texture2D(GL_RGBA32F, width, height);
  normal_ = gl::Texture2D(small, width, height);
  albedo_ = gl::Texture2D(small, width, height);
  facet_ = gl::Texture2D(small, width, height);
  if (uploaded) return;  // nothing draws into them
  depth_ = gl::Texture2D(GL_DEPTH_COMPONENT32F, width, height);
  fbo_ = gl::Framebuffer::create();
  glNamedFramebufferTexture(fbo_.id(), GL_COLOR_ATTACHMENT0, position_.id(), 0);
  glNamedFramebufferTexture(fbo_.id(), GL_COLOR_ATTACHMENT1, normal_.id(), 0);
  glNamedFramebufferTexture(fbo_.id(), GL_COLOR_ATTACHMENT2, albedo_.id(), 0);
  glNamedFramebufferTexture(fbo_.id(), GL_COLOR_ATTACHMENT3, facet_.id(), 0);
  glNamedFramebufferTexture(fbo_.id(), GL_DEPTH_ATTACHMENT, depth_.id(), 0);
  const GLenum buffers[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2, GL_COLOR_ATTACHMENT3};
  glNamedFramebufferDrawBuffers(fbo_.id(), 4, buffers);
}

void GBufferPass::upload(const cpu::GBuffer& g) {
  resize(g.width, g.height, true);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  const auto put = [&](const gl::Texture2D& t, const std::vector<glm::vec4>& v) {
    glTextureSubImage2D(t.id(), 0, 0, 0, g.width, g.height, GL_RGBA, GL_FLOAT, v.data());
  };
  put(position_, g.position);
  put(normal_, g.normal);
  put(facet_, g.facet);
  put(albedo_, g.albedo);
}

void GBufferPass::execute(const Scene& scene, const GpuScene& gpu, int width, int height) {
  resize(width, height, false);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
  glViewport(0, 0, width, height);
  const float zero[4] = {0, 0, 0, 0};
  const float one = 1.0f;
  for (GLint i = 0; i < 4; ++i) glClearNamedFramebufferfv(fbo_.id(), GL_COLOR, i, zero);
  glClearNamedFramebufferfv(fbo_.id(), GL_DEPTH, 0, &one);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);
  glUseProgram(program_.id());
  draw_instances(scene, gpu, program_.id(), [](const Instance& i) { return i.camera_visible; },
                 u_model_, u_normal_matrix_, u_mirrored_, u_cast_shadow_, u_albedo_);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace assm::render
