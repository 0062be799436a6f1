#pragma once
// Classification, view-dependent selection and packing (paper sections 3,
// 5.2 and 6): the first two of section 6's passes, done with compute-shader
// atomics per screen block instead of transform feedback; for ADAPTIVE,
// penumbra_size.comp first (the classification and eq. 5 per pixel, which
// the selection reads), then penumbra_window.comp on rows and columns (the
// smallest s_scr around each pixel).
//   inputs:  G-buffer position and normal, shadow map, HSM, discontinuity
//            buffer, LightParams and FrameParams (UBOs)
//   outputs: VisibilityBuffers (v-buffer with the exact lit and umbra values,
//            weights for the pull-push, per-pixel state, debug) and the
//            PenumbraList of selected pixels with its indirect dispatches
#include "gl/handles.h"
#include "gl/program.h"
#include "shaders/gpu_types.h"

#include <cstddef>
#include <map>
#include <vector>

namespace assm::render {

// The per-pixel buffers that selection, visibility and pull-push share.
struct VisibilityBuffers {
  gl::Texture2D v_buffer;  // R32F visibility factor
  gl::Texture2D weight;    // R32F: 1 known, 0 a gap to reconstruct
  gl::Texture2D state;     // RGBA32F: measure, cursor, done, selected
  gl::Texture2D debug;     // RGBA32F: class, lambda, kernel width, computed
  gl::Texture2D sample;    // RGBA32F: xyz where the visibility is evaluated, w the surface lattice (5.2)
  gl::Texture2D kernel;    // RG32F: eq. (1)'s kernel half size there, of the selected pixels
  gl::Texture2D penumbra_size;  // R32F: ADAPTIVE's s_scr of eq. (5) per pixel (penumbra_size.comp), then windowed
  gl::Texture2D penumbra_rows;  // R32F: penumbra_size's smallest along each row's window (penumbra_window.comp)
  gl::Texture2D penumbra_estimate;  // RGBA32F: ADAPTIVE's class, kernel half size and lambda (penumbra_size.comp)
  void ensure(int width, int height);
  // Before a light's first map: visibility 1, weight 1, no debug values.
  void clear(int width, int height);
};

// Binds what every soft pass samples per receiver: the G-buffer's position,
// normal and facet, the shadow map and its HSM (soft_visibility.glsl's inputs).
void bind_receiver_inputs(const gl::Texture2D& position, const gl::Texture2D& normal, const gl::Texture2D& facet,
                          const gl::Texture2D& shadow_map, const gl::Texture2D& hsm);

struct PenumbraCounts {
  uint32_t packed_pixels = 0;  // selected pixels of sparse blocks
  uint32_t dense_blocks = 0;   // blocks that run whole
  uint32_t gaps = 0;           // skipped penumbra pixels (reconstructed on the surface or by the pull-push)
};

// The packed list: indirect dispatch arguments, then pixels; dense blocks
// in a second buffer (layout in native/shaders/penumbra_list.glsl).
class PenumbraList {
 public:
  void ensure(int width, int height);
  void reset();       // empty, before a selection
  void bind() const;  // SSBO bindings 6 and 7 and the indirect buffer
  PenumbraCounts counts() const;
  // Read back for tests: the packed pixels and the dense blocks (x | y << 16).
  std::vector<uint32_t> packed_pixels() const;
  std::vector<uint32_t> dense_blocks() const;
  static constexpr GLintptr kPixelDispatch = offsetof(gpu::PenumbraListHeader, pixel_dispatch),
                            kBlockDispatch = offsetof(gpu::PenumbraListHeader, block_dispatch),
                            kHeader = sizeof(gpu::PenumbraListHeader);

 private:
  gl::Buffer list_, blocks_;
  size_t capacity_pixels_ = 0, capacity_blocks_ = 0;
};

class PenumbraSelectionPass {
 public:
  PenumbraSelectionPass();
  // `method` is ASSM_METHOD_SSM, _GBP06, _PCSS or _ADAPTIVE.
  void execute(int method, const gl::Texture2D& position, const gl::Texture2D& normal, const gl::Texture2D& facet,
               const gl::Texture2D& shadow_map, const gl::Texture2D& hsm, const gl::Texture2D& discontinuity,
               VisibilityBuffers& buffers, PenumbraList& list);

 private:
  gl::ComputeVariants programs_{"penumbra_selection.comp", "ASSM_METHOD"};
  gl::Program dispatch_, sizes_, window_rows_, window_columns_;
};

}  // namespace assm::render
