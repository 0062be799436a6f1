#include "render/penumbra_selection_pass.h"

#include "gl/program.h"
#include "shaders/gpu_types.h"

#include <algorithm>
#include <string>
#include <tuple>

namespace assm::render {

void VisibilityBuffers::ensure(int w, int h) {
  if (v_buffer && v_buffer.width() == w && v_buffer.height() == h) return;
  v_buffer = gl::Texture2D(GL_R32F, w, h);
  weight = gl::Texture2D(GL_R32F, w, h);
  state = gl::Texture2D(GL_RGBA32F, w, h);
  debug = gl::Texture2D(GL_RGBA32F, w, h);
  sample = gl::Texture2D(GL_RGBA32F, w, h);
  kernel = gl::Texture2D(GL_RG32F, w, h);
  penumbra_size = gl::Texture2D(GL_R32F, w, h);
  penumbra_rows = gl::Texture2D(GL_R32F, w, h);
  penumbra_estimate = gl::Texture2D(GL_RGBA32F, w, h);
}

void VisibilityBuffers::clear(int w, int h) {
  ensure(w, h);
  const float one = 1.0f, zero[4] = {0, 0, 0, 0}, no_lattice[4] = {0, 0, 0, float(ASSM_NO_LATTICE)};
  glClearTexImage(v_buffer.id(), 0, GL_RED, GL_FLOAT, &one);
  glClearTexImage(weight.id(), 0, GL_RED, GL_FLOAT, &one);
  glClearTexImage(debug.id(), 0, GL_RGBA, GL_FLOAT, zero);
  glClearTexImage(sample.id(), 0, GL_RGBA, GL_FLOAT, no_lattice);
}

namespace {
size_t blocks_for(int n) { return size_t((n + ASSM_BLOCK - 1) / ASSM_BLOCK); }
}  // namespace

void PenumbraList::ensure(int w, int h) {
  const size_t pixels = size_t(w) * size_t(h), blocks = blocks_for(w) * blocks_for(h);
  if (list_ && capacity_pixels_ >= pixels && capacity_blocks_ >= blocks) return;
  list_ = gl::Buffer::create();
  glNamedBufferStorage(list_.id(), GLsizeiptr(kHeader + 4 * pixels), nullptr, GL_DYNAMIC_STORAGE_BIT);
  blocks_ = gl::Buffer::create();
  glNamedBufferStorage(blocks_.id(), GLsizeiptr(4 * blocks), nullptr, GL_DYNAMIC_STORAGE_BIT);
  capacity_pixels_ = pixels;
  capacity_blocks_ = blocks;
}

void bind_receiver_inputs(const gl::Texture2D& position, const gl::Texture2D& normal, const gl::Texture2D& facet,
                          const gl::Texture2D& shadow_map, const gl::Texture2D& hsm) {
  glBindTextureUnit(ASSM_TEX_POSITION, position.id());
  glBindTextureUnit(ASSM_TEX_NORMAL, normal.id());
  glBindTextureUnit(ASSM_TEX_FACET, facet.id());
  glBindTextureUnit(ASSM_TEX_SHADOW_MAP, shadow_map.id());
  glBindTextureUnit(ASSM_TEX_HSM, hsm.id());
}

void PenumbraList::reset() {
  // Counts start at zero; penumbra_dispatch.comp writes the group counts.
  gpu::PenumbraListHeader header{};
  header.pixel_dispatch = {0, 1, 1, 0};
  header.block_dispatch = {0, 1, 1, 0};
  glNamedBufferSubData(list_.id(), 0, sizeof(header), &header);
}

void PenumbraList::bind() const {
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, ASSM_SSBO_PENUMBRA_LIST, list_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, ASSM_SSBO_PENUMBRA_BLOCKS, blocks_.id());
  glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, list_.id());
}

PenumbraCounts PenumbraList::counts() const {
  gpu::PenumbraListHeader header{};
  glGetNamedBufferSubData(list_.id(), 0, sizeof(header), &header);
  return {header.pixel_dispatch.w, header.block_dispatch.w, header.gaps.x};
}

std::vector<uint32_t> PenumbraList::packed_pixels() const {
  std::vector<uint32_t> out(counts().packed_pixels);
  if (!out.empty()) glGetNamedBufferSubData(list_.id(), kHeader, GLsizeiptr(4 * out.size()), out.data());
  return out;
}

std::vector<uint32_t> PenumbraList::dense_blocks() const {
  std::vector<uint32_t> out(counts().dense_blocks);
  if (!out.empty()) glGetNamedBufferSubData(blocks_.id(), 0, GLsizeiptr(4 * out.size()), out.data());
  return out;
}

PenumbraSelectionPass::PenumbraSelectionPass()
    : dispatch_(gl::make_compute_program("penumbra_dispatch.comp")),
      sizes_(gl::make_compute_program("penumbra_size.comp",
                                      {{"ASSM_METHOD", std::to_string(ASSM_METHOD_ADAPTIVE)}})),
      window_rows_(gl::make_compute_program("penumbra_window.comp", {{"ASSM_WINDOW_AXIS", "0"}})),
      window_columns_(gl::make_compute_program("penumbra_window.comp", {{"ASSM_WINDOW_AXIS", "1"}})) {}

void PenumbraSelectionPass::execute(int method, const gl::Texture2D& position, const gl::Texture2D& normal,
                                    const gl::Texture2D& facet, const gl::Texture2D& shadow_map,
                                    const gl::Texture2D& hsm, const gl::Texture2D& discontinuity,
                                    VisibilityBuffers& b, PenumbraList& list) {
  const gl::Program& program_object = programs_.get(method);
  const int w = position.width(), h = position.height();
  b.ensure(w, h);
  list.ensure(w, h);
  list.bind();
  list.reset();
  bind_receiver_inputs(position, normal, facet, shadow_map, hsm);
  if (method == ASSM_METHOD_ADAPTIVE) {
    glUseProgram(sizes_.id());
    glBindImageTexture(ASSM_IMG_PENUMBRA_SIZE, b.penumbra_size.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32F);
    glBindImageTexture(ASSM_IMG_PENUMBRA_ESTIMATE, b.penumbra_estimate.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY,
                       GL_RGBA32F);
    glDispatchCompute(GLuint(blocks_for(w)), GLuint(blocks_for(h)), 1);
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
    // The smallest s_scr within the window: rows into penumbra_rows, then
    // its columns back into penumbra_size.
    for (const auto& [program, from, to] : {std::tuple(&window_rows_, &b.penumbra_size, &b.penumbra_rows),
                                            std::tuple(&window_columns_, &b.penumbra_rows, &b.penumbra_size)}) {
      glUseProgram(program->id());
      glBindTextureUnit(ASSM_TEX_PENUMBRA_SIZE, from->id());
      glBindImageTexture(ASSM_IMG_PENUMBRA_SIZE, to->id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32F);
      glDispatchCompute(GLuint(blocks_for(w)), GLuint(blocks_for(h)), 1);
      glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
    }
  }
  glUseProgram(program_object.id());
  glBindTextureUnit(ASSM_TEX_PENUMBRA_SIZE, b.penumbra_size.id());
  glBindTextureUnit(ASSM_TEX_PENUMBRA_ESTIMATE, b.penumbra_estimate.id());
  glBindTextureUnit(ASSM_TEX_DISCONTINUITY, discontinuity.id());
  glBindImageTexture(ASSM_IMG_V_BUFFER, b.v_buffer.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32F);
  glBindImageTexture(ASSM_IMG_STATE, b.state.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA32F);
  glBindImageTexture(ASSM_IMG_DEBUG, b.debug.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA32F);
  glBindImageTexture(ASSM_IMG_WEIGHT, b.weight.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32F);
  glBindImageTexture(ASSM_IMG_SAMPLE, b.sample.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA32F);
  glBindImageTexture(ASSM_IMG_KERNEL, b.kernel.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RG32F);
  glDispatchCompute(GLuint(blocks_for(w)), GLuint(blocks_for(h)), 1);
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
  glUseProgram(dispatch_.id());
  glDispatchCompute(1, 1, 1);
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_COMMAND_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT |
                  GL_TEXTURE_FETCH_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
  glBindTextureUnit(ASSM_TEX_DISCONTINUITY, 0);
  glBindTextureUnit(ASSM_TEX_PENUMBRA_SIZE, 0);
  glBindTextureUnit(ASSM_TEX_PENUMBRA_ESTIMATE, 0);
}

}  // namespace assm::render
