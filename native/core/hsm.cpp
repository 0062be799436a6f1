// Section 3's hierarchical shadow map on the CPU: the min and max depth of
// each level's texels over the level below (the twin of shaders/hsm.comp).
#include "core/soft_visibility.h"
#include "core/visibility_terms.h"

#include <algorithm>

namespace assm {
using detail::kInf;

Hsm allocate_hsm(const ShadowMapData& sm) {
  Hsm h;
  h.size.push_back(sm.resolution);
  h.level.emplace_back(sm.depth.size());
  for (size_t k = 0; k < sm.depth.size(); ++k) h.level[0][k] = {sm.depth[k], sm.depth[k]};
  while (h.size.back() > 1) {
    const int n = (h.size.back() + 1) / 2;
    h.size.push_back(n);
    h.level.emplace_back(size_t(n) * size_t(n));
  }
  return h;
}

namespace {

// Rows [j0, j1) of level l from the level below, whose texel k has the
// bounds (lo(k), hi(k)). Texels whose four children all exist (every one
// of a power-of-two map's) take the branch-free loop; the last column and
// row of an odd level below have fewer.
template <class Lo, class Hi>
void reduce_rows(Hsm& h, int l, int j0, int j1, Lo lo, Hi hi) {
  const int n = h.size[size_t(l)], below = h.size[size_t(l) - 1];
  glm::vec2* dst = h.level[size_t(l)].data();
  const int whole_i = below / 2, whole_j = below / 2;
  for (int j = j0; j < j1; ++j) {
    int i = 0;
    glm::vec2* out = dst + size_t(j) * size_t(n);
    if (j < whole_j) {
      const size_t r0 = size_t(2 * j) * size_t(below), r1 = r0 + size_t(below);
      for (; i < whole_i; ++i) {
        const size_t a = r0 + size_t(2 * i), b = a + 1, c = r1 + size_t(2 * i), d = c + 1;
        out[i] = {std::min(std::min(lo(a), lo(b)), std::min(lo(c), lo(d))),
                  std::max(std::max(hi(a), hi(b)), std::max(hi(c), hi(d)))};
      }
    }
    for (; i < n; ++i) {
      glm::vec2 bounds(kInf, -kInf);
      for (int dj = 0; dj < 2; ++dj)
        for (int di = 0; di < 2; ++di) {
          const int x = 2 * i + di, y = 2 * j + dj;
          if (x >= below || y >= below) continue;
          const size_t k = size_t(y) * size_t(below) + size_t(x);
          bounds = {std::min(bounds.x, lo(k)), std::max(bounds.y, hi(k))};
        }
      out[i] = bounds;
    }
  }
}

}  // namespace

void reduce_hsm_rows(Hsm& h, int l, int j0, int j1) {
  if (l == 1 && h.map_depth) {  // level 0 is the map: each texel's min and max is its depth
    const float* z = h.map_depth;
    const auto depth = [z](size_t k) { return z[k]; };
    reduce_rows(h, l, j0, j1, depth, depth);
    return;
  }
  const glm::vec2* src = h.level[size_t(l) - 1].data();
  reduce_rows(h, l, j0, j1, [src](size_t k) { return src[k].x; }, [src](size_t k) { return src[k].y; });
}

Hsm build_hsm(const ShadowMapData& sm) {
  Hsm h = allocate_hsm(sm);
  for (int l = 1; l <= h.top(); ++l) reduce_hsm_rows(h, l, 0, h.size[size_t(l)]);
  return h;
}

}  // namespace assm
