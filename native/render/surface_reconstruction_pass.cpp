#include "render/surface_reconstruction_pass.h"

#include "render/hard_visibility_pass.h"
#include "shaders/gpu_types.h"

namespace assm::render {

SurfaceReconstructionPass::SurfaceReconstructionPass()
    : program_(gl::make_compute_program("surface_reconstruction.comp")) {}

void SurfaceReconstructionPass::execute(const gl::Texture2D& position, const gl::Texture2D& normal,
                                        VisibilityBuffers& b) {
  const int w = b.v_buffer.width(), h = b.v_buffer.height();
  if (!v_copy_ || v_copy_.width() != w || v_copy_.height() != h) {
    v_copy_ = gl::Texture2D(GL_R32F, w, h);
    weight_copy_ = gl::Texture2D(GL_R32F, w, h);
  }
  // The samples are read while the pixels are rewritten: read copies.
  glCopyImageSubData(b.v_buffer.id(), GL_TEXTURE_2D, 0, 0, 0, 0, v_copy_.id(), GL_TEXTURE_2D, 0, 0, 0, 0, w, h, 1);
  glCopyImageSubData(b.weight.id(), GL_TEXTURE_2D, 0, 0, 0, 0, weight_copy_.id(), GL_TEXTURE_2D, 0, 0, 0, 0, w, h, 1);
  glUseProgram(program_.id());
  glBindTextureUnit(ASSM_TEX_POSITION, position.id());
  glBindTextureUnit(ASSM_TEX_NORMAL, normal.id());
  glBindTextureUnit(ASSM_TEX_V_BUFFER, v_copy_.id());
  glBindTextureUnit(ASSM_TEX_WEIGHT, weight_copy_.id());
  glBindImageTexture(ASSM_IMG_SAMPLE, b.sample.id(), 0, GL_FALSE, 0, GL_READ_ONLY, GL_RGBA32F);
  glBindImageTexture(ASSM_IMG_V_BUFFER, b.v_buffer.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32F);
  glBindImageTexture(ASSM_IMG_WEIGHT, b.weight.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32F);
  dispatch_pixels(w, h);
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
  glBindTextureUnit(ASSM_TEX_V_BUFFER, 0);
  glBindTextureUnit(ASSM_TEX_WEIGHT, 0);
}

}  // namespace assm::render
