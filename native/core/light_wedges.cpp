#include "core/light_wedges.h"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <cmath>

namespace assm {
namespace {

double cross2(const glm::dvec2& u, const glm::dvec2& v) { return u.x * v.y - u.y * v.x; }

}  // namespace

LightWedges::LightWedges(const ShadowMapData& sm, const LightShape& light, const Receiver& r)
    : ortho_(sm.orthographic) {
  // The light's outline in its plane's frame: the polygon, or the box
  // around a round light (an edge beyond a side of the box misses the ellipse).
  std::array<glm::dvec2, kMaxSides> corners;
  int n = 0;
  if (light.round()) {
    const glm::dvec2 a = light.round_axes;
    corners[0] = {-a.x, -a.y}, corners[1] = {a.x, -a.y}, corners[2] = {a.x, a.y}, corners[3] = {-a.x, a.y};
    n = 4;
  } else {
    if (light.polygon.size() < 3 || light.polygon.size() > size_t(kMaxSides)) return;
    for (const glm::dvec2& c : light.polygon) corners[size_t(n++)] = c;
  }
  // In the plane's frame x = R (s - O), a point lifts to
  //   q = p2 + (x2 - p2) k,  k = -p.z / (x.z - p.z),
  // which is on p's far side from the plane when m = (x.z - p.z) sgn > 0,
  // sgn = sign(-p.z). For a side's line g(q) = a.q - off (affine), m g(q) =
  // g(p2) (x.z - p.z) sgn + |p.z| a.(x2 - p2): affine in x, so a plane.
  const glm::dvec3 p = r.to_plane(r.p);
  if (!(std::abs(p.z) > 0.0)) return;
  const double sgn = p.z < 0.0 ? 1.0 : -1.0, apz = std::abs(p.z);
  const glm::dmat3 rt = glm::transpose(r.plane_rot);
  const double tan = sm.tan_half;
  // A plane w.x + c in the plane's frame as a function of the sample.
  const auto at_sample = [&](const glm::dvec3& w, double c) {
    const glm::dvec3 ws = rt * w;  // w.(R (s - O)) = (R^T w).s - (R^T w).O
    return Plane{ws.x * tan, ws.y * tan, -ws.z, c - glm::dot(ws, r.plane_origin)};
  };
  towards_light_ = at_sample({0.0, 0.0, sgn}, -p.z * sgn);
  for (int k = 0; k < n; ++k) {
    const glm::dvec2 c0 = corners[size_t(k)], e = corners[size_t((k + 1) % n)] - c0;
    const glm::dvec2 a(-e.y, e.x);  // g(q) = cross2(e, q - c0) = a.q - a.c0
    const double off = glm::dot(a, c0);
    if (!(std::abs(off) > 0.0)) continue;  // the centre on the side's line: no outside to tell
    const double o = -off > 0.0 ? 1.0 : -1.0;  // the centre (q = 0) is inside: o g(q) > 0 there
    const double gp = cross2(e, glm::dvec2(p) - c0);
    const glm::dvec3 w = o * glm::dvec3(apz * a.x, apz * a.y, gp * sgn);
    const double c = o * (-gp * sgn * p.z - apz * glm::dot(a, glm::dvec2(p)));
    beyond_[size_t(sides_++)] = at_sample(w, c);
  }
}

bool LightWedges::all_below(const Plane& q, double x0, double x1, double y0, double y1, double z0, double z1,
                            double sign) const {
  if (z0 > 0.0 && z1 > 0.0) {
    // At a positive depth the greatest of sign (a x + b y) z' over the box
    // is at the corner the slopes pick, whatever the depth: two corners.
    const double x = sign * q.a > 0.0 ? x1 : x0, y = sign * q.b > 0.0 ? y1 : y0;
    for (const double z : {z0, z1})
      if (!(sign * ((q.a * x + q.b * y) * (ortho_ ? 1.0 : z) + q.c * z + q.d) < 0.0)) return false;
    return true;
  }
  for (int k = 0; k < 8; ++k) {
    const double x = (k & 1) ? x1 : x0, y = (k & 2) ? y1 : y0, z = (k & 4) ? z1 : z0;
    const double v = (q.a * x + q.b * y) * (ortho_ ? 1.0 : z) + q.c * z + q.d;
    if (!(sign * v < 0.0)) return false;
  }
  return true;
}

bool LightWedges::box_misses_light(double x0, double x1, double y0, double y1, double z0, double z1) const {
  if (sides_ == 0) return false;  // no light outline to tell by
  if (!all_below(towards_light_, x0, x1, y0, y1, z0, z1, -1.0)) return false;  // some point not towards the light
  for (int k = 0; k < sides_; ++k)
    if (all_below(beyond_[size_t(k)], x0, x1, y0, y1, z0, z1, 1.0)) return true;
  return false;
}

namespace {

// Columns [0, c) as bits, c clamped to [0, 64].
std::uint64_t first_columns(double c) {
  if (!(c > 0.0)) return 0u;
  if (!(c < 64.0)) return ~std::uint64_t(0);
  return (std::uint64_t(1) << int(c)) - 1u;
}

}  // namespace

std::uint64_t LightWedges::columns_below(const Plane& q, double x, double dx, int n, double y0, double y1, double z0,
                                         double z1, double sign) const {
  // all_below's two corners per column: at depth z the value is
  // alpha x' + beta, greatest at the column's right end where alpha > 0
  // and at its left end where alpha < 0; it is below 0 on the columns
  // before (alpha > 0) or after (alpha < 0) the one where that end
  // crosses -beta / alpha, less a margin of a millionth of a column.
  constexpr double kMargin = 1e-6;
  const std::uint64_t all = n >= 64 ? ~std::uint64_t(0) : (std::uint64_t(1) << n) - 1u;
  const double y = sign * q.b > 0.0 ? y1 : y0;
  std::uint64_t below = all;
  for (const double z : {z0, z1}) {
    const double zs = ortho_ ? 1.0 : z;
    const double alpha = sign * q.a * zs, beta = sign * (q.b * y * zs + q.c * z + q.d);
    if (!(std::abs(alpha) > 1e-300)) {
      if (!(beta < 0.0) || alpha != alpha) return 0u;  // NaN culls nothing, as in all_below
      continue;
    }
    const double u = (-beta / alpha - x) / dx;  // in columns from x
    if (u != u) return 0u;
    below &= alpha > 0.0 ? first_columns(u - 1.0 - kMargin) : all & ~first_columns(u + 1.0 + kMargin);
  }
  return below;
}

std::uint64_t LightWedges::columns_missing_light(double x, double dx, int n, double y0, double y1, double z0,
                                                 double z1) const {
  if (sides_ == 0 || !(z0 > 0.0 && z1 > 0.0) || !(dx > 0.0)) return 0u;  // all_below's eight corners: not here
  const std::uint64_t towards = columns_below(towards_light_, x, dx, n, y0, y1, z0, z1, -1.0);
  if (towards == 0u) return 0u;
  std::uint64_t beyond = 0u;
  for (int k = 0; k < sides_; ++k) beyond |= columns_below(beyond_[size_t(k)], x, dx, n, y0, y1, z0, z1, 1.0);
  return towards & beyond;
}

}  // namespace assm
