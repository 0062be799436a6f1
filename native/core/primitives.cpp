#include "core/primitives.h"

#include <cmath>
#include <numbers>
#include <vector>

namespace assm {

Mesh square_mesh(float side, float height, float cx, float cy) {
  const float h = 0.5f * side;
  const std::vector<float> p = {cx - h, cy - h, height, cx + h, cy - h, height,
                                cx + h, cy + h, height, cx - h, cy + h, height};
  const std::vector<uint32_t> t = {0, 1, 2, 0, 2, 3};
  return make_mesh(p, t, {}, {});
}

Mesh uv_sphere_mesh(const glm::vec3& c, float radius, int segments, int rings) {
  std::vector<float> p;
  std::vector<uint32_t> t;
  for (int r = 0; r <= rings; ++r)
    for (int s = 0; s <= segments; ++s) {
      const double th = std::numbers::pi * r / rings, ph = 2.0 * std::numbers::pi * s / segments;
      p.insert(p.end(), {c.x + radius * float(std::sin(th) * std::cos(ph)),
                         c.y + radius * float(std::sin(th) * std::sin(ph)), c.z + radius * float(std::cos(th))});
    }
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const uint32_t a = uint32_t(r * (segments + 1) + s), b = a + uint32_t(segments + 1);
      if (r > 0) t.insert(t.end(), {a, b, a + 1});
      if (r + 1 < rings) t.insert(t.end(), {a + 1, b, b + 1});
    }
  return make_mesh(p, t, {}, {});
}

}  // namespace assm
