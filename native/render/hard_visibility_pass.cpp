#include "render/hard_visibility_pass.h"

#include "gl/program.h"
#include "shaders/gpu_types.h"

namespace assm::render {

void dispatch_pixels(int width, int height) {
  const auto groups = [](int n) { return GLuint((n + ASSM_COMPUTE_GROUP - 1) / ASSM_COMPUTE_GROUP); };
  glDispatchCompute(groups(width), groups(height), 1);
}

HardVisibilityPass::HardVisibilityPass() : program_(gl::make_compute_program("hard_visibility.comp")) {}

void HardVisibilityPass::clear(int w, int h) {
  if (!v_buffer_ || v_buffer_.width() != w || v_buffer_.height() != h) v_buffer_ = gl::Texture2D(GL_R32F, w, h);
  const float one = 1.0f;
  glClearTexImage(v_buffer_.id(), 0, GL_RED, GL_FLOAT, &one);
}

void HardVisibilityPass::execute(const gl::Texture2D& position, const gl::Texture2D& normal,
                                 const gl::Texture2D& facet, const gl::Texture2D& shadow_map) {
  const int w = position.width(), h = position.height();
  if (!v_buffer_ || v_buffer_.width() != w || v_buffer_.height() != h) clear(w, h);
  glUseProgram(program_.id());
  glBindTextureUnit(ASSM_TEX_POSITION, position.id());
  glBindTextureUnit(ASSM_TEX_NORMAL, normal.id());
  glBindTextureUnit(ASSM_TEX_FACET, facet.id());
  glBindTextureUnit(ASSM_TEX_SHADOW_MAP, shadow_map.id());
  glBindImageTexture(ASSM_IMG_V_BUFFER, v_buffer_.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32F);
  dispatch_pixels(w, h);
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
}

}  // namespace assm::render
