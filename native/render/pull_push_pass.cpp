#include "render/pull_push_pass.h"

#include "gl/program.h"
#include "render/hard_visibility_pass.h"
#include "shaders/gpu_types.h"

namespace assm::render {

PullPushPass::PullPushPass() : program_(gl::make_compute_program("pull_push.comp")) {
  u_mode_ = glGetUniformLocation(program_.id(), "u_mode");
  u_size_ = glGetUniformLocation(program_.id(), "u_size");
}

void PullPushPass::execute(const gl::Texture2D& v_buffer, const gl::Texture2D& weight) {
  const int w = v_buffer.width(), h = v_buffer.height();
  if (levels_.empty() || levels_[0].width() != w || levels_[0].height() != h) {
    levels_.clear();
    for (int lw = w, lh = h;; lw = (lw + 1) / 2, lh = (lh + 1) / 2) {
      levels_.emplace_back(GL_RG32F, lw, lh);
      if (lw == 1 && lh == 1) break;
    }
  }
  const GLuint p = program_.id();
  glUseProgram(p);
  glBindImageTexture(ASSM_IMG_V_BUFFER, v_buffer.id(), 0, GL_FALSE, 0, GL_READ_WRITE, GL_R32F);
  glBindImageTexture(ASSM_IMG_WEIGHT, weight.id(), 0, GL_FALSE, 0, GL_READ_ONLY, GL_R32F);
  const auto run = [&](int mode, const gl::Texture2D& fine, const gl::Texture2D& coarse, const gl::Texture2D& out) {
    glProgramUniform1i(p, u_mode_, mode);
    glProgramUniform2i(p, u_size_, out.width(), out.height());
    glBindImageTexture(ASSM_IMG_FINER, fine.id(), 0, GL_FALSE, 0, GL_READ_WRITE, GL_RG32F);
    glBindImageTexture(ASSM_IMG_COARSER, coarse.id(), 0, GL_FALSE, 0, GL_READ_WRITE, GL_RG32F);
    dispatch_pixels(out.width(), out.height());
    glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
  };
  const size_t n = levels_.size();
  run(0, levels_[0], levels_[std::min<size_t>(1, n - 1)], levels_[0]);
  for (size_t l = 0; l + 1 < n; ++l) run(1, levels_[l], levels_[l + 1], levels_[l + 1]);
  for (size_t l = n - 1; l-- > 1;) run(2, levels_[l], levels_[l + 1], levels_[l]);
  if (n > 1) run(3, levels_[0], levels_[1], levels_[0]);
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
}

}  // namespace assm::render
