#include "render/hsm_pass.h"

#include "gl/program.h"
#include "render/hard_visibility_pass.h"
#include "shaders/gpu_types.h"

#include <algorithm>
#include <bit>

namespace assm::render {

HsmPass::HsmPass() : program_(gl::make_compute_program("hsm.comp")) {
  u_level_ = glGetUniformLocation(program_.id(), "u_level");
}

void HsmPass::execute(const gl::Texture2D& shadow_map) {
  const int n = shadow_map.width();
  const int levels = std::bit_width(unsigned(n));
  if (!hsm_ || hsm_.width() != n) {
    hsm_ = gl::Texture2D(GL_RG32F, n, n, levels);
    // texelFetch at level > 0 needs a mipmapped minification filter.
    glTextureParameteri(hsm_.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
  }
  glUseProgram(program_.id());
  glBindTextureUnit(ASSM_TEX_SHADOW_MAP, shadow_map.id());
  for (int l = 0; l < levels; ++l) {
    glProgramUniform1i(program_.id(), u_level_, l);
    glBindImageTexture(ASSM_IMG_FINER, hsm_.id(), std::max(l - 1, 0), GL_FALSE, 0, GL_READ_ONLY, GL_RG32F);
    glBindImageTexture(ASSM_IMG_COARSER, hsm_.id(), l, GL_FALSE, 0, GL_WRITE_ONLY, GL_RG32F);
    const int size = std::max(n >> l, 1);
    dispatch_pixels(size, size);
    glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT);
  }
}

}  // namespace assm::render
