#pragma once
// Pull-push reconstruction of the sparse v-buffer (paper section 5.2,
// Gortler et al. 1996); definition and CPU reference in core/pull_push.h.
//   inputs:  v-buffer and weights (1 known, 0 gap)
//   outputs: the v-buffer, gaps filled in place
#include "gl/handles.h"

#include <vector>

namespace assm::render {

class PullPushPass {
 public:
  PullPushPass();
  void execute(const gl::Texture2D& v_buffer, const gl::Texture2D& weight);

 private:
  gl::Program program_;
  GLint u_mode_, u_size_;
  std::vector<gl::Texture2D> levels_;  // RG32F (value, weight), sizes halved rounding up
};

}  // namespace assm::render
