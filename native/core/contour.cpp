#include "core/contour.h"
#include "shaders/contour_table.h"

#include <bit>
#include <cstdint>

namespace assm {
namespace {

#define ASSM_RULE(n, ax, axt, ay, ayt, ha, bx, bxt, by, byt, hb) \
  {n, ax, axt, ay, ayt, ha, bx, bxt, by, byt, hb},
constexpr int kRules[16][ASSM_RULE_SIZE] = {ASSM_CONTOUR_RULES};
#undef ASSM_RULE

float cross2(const glm::vec2& u, const glm::vec2& v) { return u.x * v.y - u.y * v.x; }

// The side of the end point (x0 + xt t, y0 + yt t): x is fixed on a vertical side.
int side_of(int x0, int xt, int y0) { return xt == 0 ? (x0 > 0 ? kRight : kLeft) : (y0 > 0 ? kTop : kBottom); }

}  // namespace

glm::vec2 block_sample_centre(int k) {
  return {(k == 1 || k == 2) ? 1.0f : -1.0f, k >= 2 ? 1.0f : -1.0f};
}

int contour_edges(unsigned mask, float t, std::array<ContourEdge, 2>& out) {
  const int* r = kRules[mask & 15u];
  const int n = r[0];
  if (n == 0) return 0;
  out[0] = {{float(r[1]) + float(r[2]) * t, float(r[3]) + float(r[4]) * t},
            {float(r[6]) + float(r[7]) * t, float(r[8]) + float(r[9]) * t},
            r[5],
            r[10],
            side_of(r[1], r[2], r[3]),
            side_of(r[6], r[7], r[8])};
  if (n == 2)
    out[1] = {-out[0].a, -out[0].b, (r[5] + 2) % 4, (r[10] + 2) % 4, (out[0].side_a + 2) % 4, (out[0].side_b + 2) % 4};
  return n;
}

bool inside_contour(unsigned mask, float t, const glm::vec2& q) {
  if ((mask & 15u) == 15u) return true;
  std::array<ContourEdge, 2> e;
  const int n = contour_edges(mask, t, e);
  for (int i = 0; i < n; ++i)
    if (cross2(e[size_t(i)].b - e[size_t(i)].a, q - e[size_t(i)].a) < 0.0f) return true;
  return false;
}

const ContourRules& contour_rules(float t) {
  // Two slots: a light's walks alternate between its t and 1 where levels blend.
  thread_local std::array<ContourRules, 2> cache{};
  thread_local std::array<bool, 2> filled{};
  thread_local int next = 0;
  for (int s = 0; s < 2; ++s)
    if (filled[size_t(s)] && std::bit_cast<std::uint32_t>(cache[size_t(s)].t) == std::bit_cast<std::uint32_t>(t))
      return cache[size_t(s)];
  ContourRules& r = cache[size_t(next)];
  filled[size_t(next)] = true;
  next ^= 1;
  r.t = t;
  for (unsigned m = 0; m < 16u; ++m) r.count[m] = contour_edges(m, t, r.edges[m]);
  return r;
}

}  // namespace assm
