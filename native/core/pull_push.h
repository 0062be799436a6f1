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
#include <vector>

namespace assm {

// `value` and `weight`: width x height, row-major; returns the full buffer.
std::vector<float> pull_push(const std::vector<float>& value, const std::vector<float>& weight, int width,
                             int height);

}  // namespace assm
