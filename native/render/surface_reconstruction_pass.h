#pragma once
// Section 5.2's reconstruction on the surface (core/surface_lattice.h):
// every pixel of a lattice takes the interpolation of its cell's samples
// where they are all found; the pull-push fills the gaps left.
//   inputs:  G-buffer position and normal, FrameParams (UBO), the
//            VisibilityBuffers' v-buffer, weights and samples
//   outputs: the v-buffer and weights, rebuilt pixels of weight 1
#include "gl/handles.h"
#include "gl/program.h"
#include "render/penumbra_selection_pass.h"

namespace assm::render {

class SurfaceReconstructionPass {
 public:
  SurfaceReconstructionPass();
  void execute(const gl::Texture2D& position, const gl::Texture2D& normal, VisibilityBuffers& buffers);

 private:
  gl::Program program_;
  gl::Texture2D v_copy_, weight_copy_;  // what the pass reads, R32F
};

}  // namespace assm::render
