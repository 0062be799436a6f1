#include "render/shade_pass.h"

#include "gl/program.h"
#include "render/hard_visibility_pass.h"
#include "shaders/gpu_types.h"

namespace assm::render {

ShadePass::ShadePass() : program_(gl::make_compute_program("shade.comp")) {}

void ShadePass::clear(int width, int height) {
  if (!radiance_ || radiance_.width() != width || radiance_.height() != height) {
    radiance_ = gl::Texture2D(GL_RGBA32F, width, height);
    weights_ = gl::Texture2D(GL_RG32F, width, height);
  }
  const float zero[4] = {0, 0, 0, 0};
  glClearTexImage(radiance_.id(), 0, GL_RGBA, GL_FLOAT, zero);
  glClearTexImage(weights_.id(), 0, GL_RG, GL_FLOAT, zero);
}

void ShadePass::accumulate(const gl::Texture2D& position, const gl::Texture2D& normal,
                           const gl::Texture2D& albedo, const gl::Texture2D& v_buffer) {
  glUseProgram(program_.id());
  glBindTextureUnit(ASSM_TEX_POSITION, position.id());
  glBindTextureUnit(ASSM_TEX_NORMAL, normal.id());
  glBindTextureUnit(ASSM_TEX_ALBEDO, albedo.id());
  glBindTextureUnit(ASSM_TEX_V_BUFFER, v_buffer.id());
  glBindImageTexture(ASSM_IMG_RADIANCE, radiance_.id(), 0, GL_FALSE, 0, GL_READ_WRITE, GL_RGBA32F);
  glBindImageTexture(ASSM_IMG_SHADE_WEIGHTS, weights_.id(), 0, GL_FALSE, 0, GL_READ_WRITE, GL_RG32F);
  dispatch_pixels(position.width(), position.height());
  glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT);
}

}  // namespace assm::render
