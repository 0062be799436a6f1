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

void reduce_hsm_rows(Hsm& h, int l, int j0, int j1) {
  const int n = h.size[size_t(l)], below = h.size[size_t(l) - 1];
  const std::vector<glm::vec2>& src = h.level[size_t(l) - 1];
  std::vector<glm::vec2>& dst = h.level[size_t(l)];
  // Texels whose four children all exist (every one of a power-of-two
  // map's) take the branch-free loop; the last column and row of an odd
  // level below have fewer.
  const int whole_i = below / 2, whole_j = below / 2;
  if (l == 1 && h.map_depth) {  // level 0 is the map: each texel's min and max is its depth
    for (int j = j0; j < j1; ++j) {
      int i = 0;
      glm::vec2* out = h.level[1].data() + size_t(j) * size_t(n);
      if (j < whole_j) {
        const float* r0 = h.map_depth + size_t(2 * j) * size_t(below);
        const float* r1 = r0 + below;
        for (; i < whole_i; ++i) {
          const float a = r0[2 * i], b = r0[2 * i + 1], c = r1[2 * i], d = r1[2 * i + 1];
          out[i] = {std::min(std::min(a, b), std::min(c, d)), std::max(std::max(a, b), std::max(c, d))};
        }
      }
      for (; i < n; ++i) {
        glm::vec2 b(kInf, -kInf);
        for (int dj = 0; dj < 2; ++dj)
          for (int di = 0; di < 2; ++di) {
            const int x = 2 * i + di, y = 2 * j + dj;
            if (x >= below || y >= below) continue;
            const float v = h.map_depth[size_t(y) * size_t(below) + size_t(x)];
            b = {std::min(b.x, v), std::max(b.y, v)};
          }
        out[i] = b;
      }
    }
    return;
  }
  for (int j = j0; j < j1; ++j) {
    int i = 0;
    if (j < whole_j) {
      const glm::vec2* r0 = src.data() + size_t(2 * j) * size_t(below);
      const glm::vec2* r1 = r0 + below;
      glm::vec2* out = dst.data() + size_t(j) * size_t(n);
      for (; i < whole_i; ++i) {
        const glm::vec2 a = r0[2 * i], b = r0[2 * i + 1], c = r1[2 * i], d = r1[2 * i + 1];
        out[i] = {std::min(std::min(a.x, b.x), std::min(c.x, d.x)), std::max(std::max(a.y, b.y), std::max(c.y, d.y))};
      }
    }
    for (; i < n; ++i) {
      glm::vec2 b(kInf, -kInf);
      for (int dj = 0; dj < 2; ++dj)
        for (int di = 0; di < 2; ++di) {
          const int x = 2 * i + di, y = 2 * j + dj;
          if (x >= below || y >= below) continue;
          const glm::vec2 v = src[size_t(y) * size_t(below) + size_t(x)];
          b = {std::min(b.x, v.x), std::max(b.y, v.y)};
        }
      dst[size_t(j) * size_t(n) + size_t(i)] = b;
    }
  }
}

Hsm build_hsm(const ShadowMapData& sm) {
  Hsm h = allocate_hsm(sm);
  for (int l = 1; l <= h.top(); ++l) reduce_hsm_rows(h, l, 0, h.size[size_t(l)]);
  return h;
}

}  // namespace assm
