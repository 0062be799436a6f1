#include "render/pull_push_pass.h"

#include "gl/program.h"
#include "render/hard_visibility_pass.h"
#include "shaders/gpu_types.h"

namespace assm::render {

PullPushPass::PullPushPass() : program_(gl::make_compute_program("pull_push.comp")) {
  u_mode_ = glGetUniformLocation(program_.id(), "u_mode");
  u_size_ = glGetUniformLocation(program_.id(), "u_size");
  u_read_size_ = glGetUniformLocation(program_.id(), "u_read_size");
  u_fine_origin_ = glGetUniformLocation(program_.id(), "u_fine_origin");
}

void PullPushPass::execute(const gl::Texture2D& v_buffer, const gl::Texture2D& weight, glm::ivec2 origin) {
  const int w = v_buffer.width(), h = v_buffer.height();
  // The grid's levels (core/pull_push.h): level 0 the image behind `origin`
  // empty texels, each coarser one half its finer one's grid, rounding up.
  std::vector<glm::ivec2> size{{w, h}};
  for (glm::ivec2 s = glm::ivec2(w, h) + origin; s.x > 1 || s.y > 1;) {
    s = (s + 1) / 2;
    size.push_back(s);
  }
  constexpr int pad = (1 << ASSM_PULL_PUSH_ANCHOR_LEVELS) - 1;  // the largest origin
  if (levels_.empty() || levels_[0].width() != w || levels_[0].height() != h) {
    levels_.clear();
    levels_.emplace_back(GL_RG32F, w, h);
    for (glm::ivec2 s(w + pad, h + pad); s.x > 1 || s.y > 1;) {
      s = (s + 1) / 2;
      levels_.emplace_back(GL_RG32F, s.x, s.y);
    }
  }
  const GLuint p = program_.id();
  glUseProgram(p);
  glBindImageTexture(ASSM_IMG_V_BUFFER, v_buffer.id(), 0, GL_FALSE, 0, GL_READ_WRITE, GL_R32F);
  glBindImageTexture(ASSM_IMG_WEIGHT, weight.id(), 0, GL_FALSE, 0, GL_READ_ONLY, GL_R32F);
  // Writes level `out` from level `read` (its finer one to pull, its
  // coarser one to push).
  const auto run = [&](int mode, size_t fine, size_t out, size_t read) {
    const size_t coarse = std::min(fine + 1, levels_.size() - 1);
    glProgramUniform1i(p, u_mode_, mode);
    glProgramUniform2i(p, u_size_, size[out].x, size[out].y);
    glProgramUniform2i(p, u_read_size_, size[read].x, size[read].y);
    const glm::ivec2 o = fine == 0 ? origin : glm::ivec2(0);
    glProgramUniform2i(p, u_fine_origin_, o.x, o.y);
    glBindImageTexture(ASSM_IMG_FINER, levels_[fine].id(), 0, GL_FALSE, 0, GL_READ_WRITE, GL_RG32F);
    glBindImageTexture(ASSM_IMG_COARSER, levels_[coarse].id(), 0, GL_FALSE, 0, GL_READ_WRITE, GL_RG32F);
    dispatch_pixels(size[out].x, size[out].y);
    glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
  };
  const size_t n = size.size();
  run(0, 0, 0, 0);
  for (size_t l = 0; l + 1 < n; ++l) run(1, l, l + 1, l);
  for (size_t l = n - 1; l-- > 1;) run(2, l, l, l + 1);
  if (n > 1) run(3, 0, 0, 1);
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
}

}  // namespace assm::render
