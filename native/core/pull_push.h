#pragma once
// Pull-push reconstruction of a sparse v-buffer (Gortler et al. 1996, as
// used in the paper's section 5.2), CPU reference of pull_push.comp.
//
// Pull: level k+1 texel i = the weighted mean of the level k texels 2i - 1
//   .. 2i + 2 under the tent (1, 3, 3, 1) / 4 per axis (Gortler's filter,
//   the push's bilinear transposed), weight min(1, the sum of tent x
//   weight); levels halve (rounding up) down to 1x1.
// Push: from the coarsest level up, v_k <- w_k v_k + (1 - w_k) B(v_{k+1}),
//   B the bilinear up-sampling (texel centres, clamped at the borders).
// Pixels of weight 1 keep their value; gaps (weight 0) are filled.
//
// The pyramid is anchored to the world, as section 5.2's pattern is
// (core/screen_selection.h): pixel (x, y) sits at (x, y) + origin on the
// pyramid's grid, where `origin` keeps the world origin's image on one
// fixed texel of the first ASSM_PULL_PUSH_ANCHOR_LEVELS levels
// (pull_push_origin). A screen-anchored pyramid groups a pixel's samples
// into other 2x2 blocks when the camera moves by one pixel, and its gaps
// change value though the samples did not; anchored, a pan by whole pixels
// moves the image and the pyramid together. The grid's first `origin`
// columns and rows hold no pixels (weight 0), so origin (0, 0) is the plain
// pull-push.
#include "shaders/gpu_types.h"

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>

#include <functional>
#include <vector>

namespace assm {

// The pyramid of one reconstruction. Each level's rows depend only on the
// level below (pull) or above (push), so a level's rows can run in
// parallel: run(rows, f) calls f(y0, y1) over row ranges covering
// [0, rows), in any order and on any thread.
// The pyramid's origin for a camera (`view_proj`, world -> clip) and image:
// (-floor(the world origin's pixel coordinates)) mod 2^ASSM_PULL_PUSH_ANCHOR_LEVELS,
// GL window coordinates (row 0 at the bottom); (0, 0) where the world
// origin is behind the camera.
glm::ivec2 pull_push_origin(const glm::mat4& view_proj, int width, int height);

class PullPush {
 public:
  using RowRunner = std::function<void(int rows, const std::function<void(int, int)>& f)>;
  // `value` and `weight`: width x height, row-major. The pyramid's buffers
  // live on between calls of the same size.
  void run(std::vector<float>& value, const std::vector<float>& weight, int width, int height,
           glm::ivec2 origin, const RowRunner& rows);

 private:
  struct Level {
    int w = 0, h = 0;  // stored texels
    glm::ivec2 o{0};   // the grid position of stored texel (0, 0): the origin at level 0
    std::vector<float> v, wt;
  };
  void pull_rows(size_t l, int y0, int y1);  // levels_[l] from levels_[l - 1]
  void push_rows(size_t l, int y0, int y1);  // levels_[l] from levels_[l + 1]
  std::vector<Level> levels_;
};

// The whole reconstruction on the calling thread; returns the full buffer.
std::vector<float> pull_push(const std::vector<float>& value, const std::vector<float>& weight, int width,
                             int height, glm::ivec2 origin = glm::ivec2(0));

}  // namespace assm
