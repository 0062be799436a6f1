#pragma once
// Discontinuity buffer (paper section 5.2): a thresholded Sobel filter on
// the camera depth and normals, widened beyond the largest pixel spacing so
// that the view-dependent selection samples fully near receiver edges.
//   inputs:  G-buffer position and normal, FrameParams (UBO), radius
//   outputs: discontinuity buffer (R8: 1 near a discontinuity)
#include "gl/handles.h"

namespace assm::render {

class DiscontinuityPass {
 public:
  DiscontinuityPass();
  void execute(const gl::Texture2D& position, const gl::Texture2D& normal, int radius);
  const gl::Texture2D& discontinuity() const { return marks_; }

 private:
  gl::Program program_;
  GLint u_mode_, u_radius_;
  gl::Texture2D marks_, widened_x_;
};

}  // namespace assm::render
