#include "render/discontinuity_pass.h"

#include "gl/program.h"
#include "render/hard_visibility_pass.h"
#include "shaders/gpu_types.h"

namespace assm::render {

DiscontinuityPass::DiscontinuityPass() : program_(gl::make_compute_program("discontinuity.comp")) {
  u_mode_ = glGetUniformLocation(program_.id(), "u_mode");
  u_radius_ = glGetUniformLocation(program_.id(), "u_radius");
}

void DiscontinuityPass::execute(const gl::Texture2D& position, const gl::Texture2D& normal, int radius) {
  const int w = position.width(), h = position.height();
  if (!marks_ || marks_.width() != w || marks_.height() != h) {
    marks_ = gl::Texture2D(GL_R8, w, h);
    widened_x_ = gl::Texture2D(GL_R8, w, h);
  }
  glUseProgram(program_.id());
  glProgramUniform1i(program_.id(), u_radius_, radius);
  glBindTextureUnit(ASSM_TEX_POSITION, position.id());
  glBindTextureUnit(ASSM_TEX_NORMAL, normal.id());
  // Sobel into marks_, widened along x into widened_x_, then along y back.
  const gl::Texture2D* out[3] = {&marks_, &widened_x_, &marks_};
  const gl::Texture2D* in[3] = {nullptr, &marks_, &widened_x_};
  for (int mode = 0; mode < 3; ++mode) {
    glProgramUniform1i(program_.id(), u_mode_, mode);
    if (in[mode]) glBindTextureUnit(ASSM_TEX_DISCONTINUITY, in[mode]->id());
    glBindImageTexture(ASSM_IMG_MARKS, out[mode]->id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R8);
    dispatch_pixels(w, h);
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
  }
  glBindTextureUnit(ASSM_TEX_DISCONTINUITY, 0);
}

}  // namespace assm::render
