#include "render/soft_visibility_pass.h"

#include "gl/program.h"
#include "shaders/gpu_types.h"

#include <string>

namespace assm::render {

void SoftVisibilityPass::execute(int method, const gl::Texture2D& position, const gl::Texture2D& normal,
                                 const gl::Texture2D& facet, const gl::Texture2D& shadow_map, const gl::Texture2D& hsm,
                                 const PenumbraList& list, VisibilityBuffers& b, const FrameToken& token) {
  const gl::Program& program_object = programs_.get(method);
  if (!unfinished_) {
    unfinished_ = gl::Buffer::create();
    glNamedBufferStorage(unfinished_.id(), 2 * sizeof(GLuint), nullptr, GL_DYNAMIC_STORAGE_BIT);
  }
  const GLuint program = program_object.id();
  glUseProgram(program);
  glProgramUniform1i(program, glGetUniformLocation(program, "u_budget"), budget_);
  const GLint u_pass = glGetUniformLocation(program, "u_pass");
  const GLint u_mode = glGetUniformLocation(program, "u_mode");
  const GLint u_stage = glGetUniformLocation(program, "u_stage");
  bind_receiver_inputs(position, normal, facet, shadow_map, hsm);
  glBindImageTexture(ASSM_IMG_V_BUFFER, b.v_buffer.id(), 0, GL_FALSE, 0, GL_READ_WRITE, GL_R32F);
  glBindImageTexture(ASSM_IMG_STATE, b.state.id(), 0, GL_FALSE, 0, GL_READ_WRITE, GL_RGBA32F);
  glBindImageTexture(ASSM_IMG_DEBUG, b.debug.id(), 0, GL_FALSE, 0, GL_READ_ONLY, GL_RGBA32F);
  glBindImageTexture(ASSM_IMG_SAMPLE, b.sample.id(), 0, GL_FALSE, 0, GL_READ_ONLY, GL_RGBA32F);
  glBindImageTexture(ASSM_IMG_KERNEL, b.kernel.id(), 0, GL_FALSE, 0, GL_READ_ONLY, GL_RG32F);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, ASSM_SSBO_UNFINISHED, unfinished_.id());
  list.bind();
  passes_ = 0;
  // ADAPTIVE: stage 0 at level floor(lambda), stage 1 at the blended level.
  const int stages = method == ASSM_METHOD_ADAPTIVE ? 2 : 1;
  const GLuint zeros[2] = {0, 0};
  glNamedBufferSubData(unfinished_.id(), 0, sizeof(zeros), zeros);
  for (int stage = 0; stage < stages; ++stage) {
    if (stage == 1) {  // nothing near a level change: no second stage
      GLuint blend = 0;
      glGetNamedBufferSubData(unfinished_.id(), sizeof(GLuint), sizeof(blend), &blend);
      if (blend == 0) break;
    }
    glProgramUniform1i(program, u_stage, stage);
    GLuint unfinished = 1;
    for (int pass = 0; unfinished > 0 && pass < kMaxPasses; ++pass, ++passes_) {
      const GLuint zero = 0;
      glNamedBufferSubData(unfinished_.id(), 0, sizeof(zero), &zero);
      glProgramUniform1i(program, u_pass, pass);
      // The dense blocks whole, then the packed pixels (section 6).
      glProgramUniform1i(program, u_mode, 1);
      glDispatchComputeIndirect(PenumbraList::kBlockDispatch);
      glProgramUniform1i(program, u_mode, 0);
      glDispatchComputeIndirect(PenumbraList::kPixelDispatch);
      glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT |
                      GL_TEXTURE_FETCH_BARRIER_BIT);
      glGetNamedBufferSubData(unfinished_.id(), 0, sizeof(unfinished), &unfinished);
      token.check();  // the read-back waited for the dispatches: a cancel stops here
    }
  }
}

}  // namespace assm::render
