#include "render/receiver_window_pass.h"

#include "gl/program.h"
#include "render/hard_visibility_pass.h"
#include "shaders/gpu_types.h"

#include <glm/gtc/type_ptr.hpp>

#include <bit>
#include <cstdint>

namespace assm::render {
namespace {

// Inverse of receiver_window.comp's key().
float from_key(uint32_t k) {
  return std::bit_cast<float>((k & 0x80000000u) ? k & 0x7FFFFFFFu : ~k);
}

}  // namespace

ReceiverWindowPass::ReceiverWindowPass() : program_(gl::make_compute_program("receiver_window.comp")) {
  u_view_ = glGetUniformLocation(program_.id(), "u_view");
  u_ortho_ = glGetUniformLocation(program_.id(), "u_ortho");
  u_z_near_ = glGetUniformLocation(program_.id(), "u_z_near");
  keys_ = gl::Buffer::create();
  glNamedBufferStorage(keys_.id(), 5 * sizeof(uint32_t), nullptr, GL_DYNAMIC_STORAGE_BIT);
}

ReceiverWindow ReceiverWindowPass::execute(const gl::Texture2D& position, const ShadowFrustum& view) {
  const uint32_t init[5] = {0xFFFFFFFFu, 0xFFFFFFFFu, 0u, 0u, 0u};
  glNamedBufferSubData(keys_.id(), 0, sizeof(init), init);
  glUseProgram(program_.id());
  glProgramUniformMatrix4fv(program_.id(), u_view_, 1, GL_FALSE, glm::value_ptr(view.view));
  glProgramUniform1i(program_.id(), u_ortho_, view.orthographic ? 1 : 0);
  glProgramUniform1f(program_.id(), u_z_near_, view.z_near);
  glBindTextureUnit(ASSM_TEX_POSITION, position.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, ASSM_SSBO_RECEIVER_WINDOW, keys_.id());
  dispatch_pixels(position.width(), position.height());
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  uint32_t k[5];
  glGetNamedBufferSubData(keys_.id(), 0, sizeof(k), k);
  ReceiverWindow w;
  if (k[0] == 0xFFFFFFFFu) return w;  // no receiver in front of the light
  w.lo = {from_key(k[0]), from_key(k[1])};
  w.hi = {from_key(k[2]), from_key(k[3])};
  w.depth_max = from_key(k[4]);
  return w;
}

}  // namespace assm::render
