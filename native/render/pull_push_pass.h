#pragma once
// Pull-push reconstruction of the sparse v-buffer (paper section 5.2,
// Gortler et al. 1996); definition and CPU reference in core/pull_push.h.
//   inputs:  v-buffer and weights (1 known, 0 gap)
//   outputs: the v-buffer, gaps filled in place
#include "gl/handles.h"

#include <glm/vec2.hpp>

#include <vector>

namespace assm::render {

class PullPushPass {
 public:
  PullPushPass();
  // `origin`: the pyramid's grid position of pixel (0, 0) (pull_push_origin).
  void execute(const gl::Texture2D& v_buffer, const gl::Texture2D& weight, glm::ivec2 origin = glm::ivec2(0));

 private:
  gl::Program program_;
  GLint u_mode_, u_size_, u_read_size_, u_fine_origin_;
  // RG32F (value, weight): level 0 the image, the others the grid's levels,
  // sized for the largest origin and used in part (u_size, u_read_size).
  std::vector<gl::Texture2D> levels_;
};

}  // namespace assm::render
