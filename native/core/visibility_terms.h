#pragma once
// Terms shared by the CPU visibility of section 4 (soft_visibility.cpp), of
// section 5.1 (adaptive_visibility.cpp) and of the baselines
// (baselines.cpp); not part of the core's interface.
#include "core/soft_visibility.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <limits>
#include <utility>

namespace assm::detail {

inline constexpr float kInf = std::numeric_limits<float>::infinity();

inline double cross(const glm::dvec2& u, const glm::dvec2& v) { return u.x * v.y - u.y * v.x; }

// r's measure of `light`'s visible part: with r's facet plane where the
// light reaches below it (elsewhere clipping to it changes nothing, and the
// chain sums of core/chain_integral.h stay usable).
inline LightPlaneMeasure make_measure(const Receiver& r, Integral integral, const LightShape& light) {
  LightPlaneMeasure m{integral, r.to_plane(r.p), r.plane_rot * r.n};
  if (integral == Integral::Weighted && r.has_facet()) {
    const glm::dvec3 f = r.plane_rot * r.facet;
    if (!light_above(light, m.receiver, f)) m.facet = f;
  }
  return m;
}

inline double light_measure(const LightShape& light, const LightPlaneMeasure& m) {
  return light.round() ? round_light_measure(light.round_axes, m) : m(light.polygon);
}

// The unshadowed measure that `visible`, m's measure of the whole light, is
// a share of: without the facet's plane (the part below it is dark, not
// absent).
inline double unshadowed_measure(const LightShape& light, LightPlaneMeasure m, double visible) {
  if (m.facet == glm::dvec3(0.0)) return visible;
  m.facet = glm::dvec3(0.0);
  return light_measure(light, m);
}

inline double edge_measure(const glm::dvec2& a, const glm::dvec2& b, const LightShape& light, const LightPlaneMeasure& m) {
  return light.round() ? round_edge_contribution(a, b, light.round_axes, m) : edge_contribution(a, b, light.polygon, m);
}

// Back-projects the light-space point x (closer to the light than p) from p
// onto the light plane (z = 0 of the receiver's plane frame).
// `p_plane` is r.to_plane(r.p), hoisted out of the caller's loop.
// plane_image: the same for a point x already in the plane's frame, w its
// height x.z - p_plane.z above p's plane parallel to the light's.
inline glm::dvec2 plane_image(const glm::dvec3& p_plane, const glm::dvec3& x, double w) {
  const double k = -p_plane.z / w;
  return glm::dvec2(p_plane) + (glm::dvec2(x) - glm::dvec2(p_plane)) * k;
}
inline glm::dvec2 back_project(const Receiver& r, const glm::dvec3& p_plane, const glm::dvec3& x_light) {
  const glm::dvec3 x = r.to_plane(x_light);
  return plane_image(p_plane, x, x.z - p_plane.z);
}
inline glm::dvec2 back_project(const Receiver& r, const glm::dvec3& x_light) {
  return back_project(r, r.to_plane(r.p), x_light);
}

// A point back-projected for section 4.2, with what bounded_edge needs where
// its image is unbounded. A light with a radius back-projects onto the disk
// facing p, which leans from the map's plane: a sample closer to the map's
// plane than p (the depth test) can lie behind p's plane parallel to the
// disk, on no ray from p to the light, and back_project then lifts it
// through p by a negative or unbounded factor.
struct LiftedPoint {
  glm::dvec2 at;     // back_project's image (used where `bounded`)
  glm::dvec3 plane;  // the point in the light plane's frame
  // Its image `at` is used as it is: in front of p's plane and, as
  // lift_point decides, imaged within `bound` (which float needs; in
  // double any image in front of p serves, far or not: bounded_edge).
  bool bounded = false;
};

// The half widths within which lifts are kept: ASSM_LIFT_BOUND light half
// extents (the light lies inside).
inline glm::dvec2 lift_bound(const LightShape& light) { return ASSM_LIFT_BOUND * light.half_extent; }

// back_project's image where x lies in front of p's plane parallel to the
// light's, else +inf (x on no ray from p to the light).
inline glm::dvec2 back_project_in_front(const Receiver& r, const glm::dvec3& p_plane, const glm::dvec3& x_light) {
  const glm::dvec3 x = r.to_plane(x_light);
  const double w = x.z - p_plane.z;
  return w > 0.0 ? plane_image(p_plane, x, w) : glm::dvec2(kInf);
}

inline LiftedPoint lift_point(const Receiver& r, const glm::dvec3& p_plane, const glm::dvec3& x_light,
                              const glm::dvec2& bound) {
  LiftedPoint l;
  l.plane = r.to_plane(x_light);
  const double w = l.plane.z - p_plane.z;
  l.at = plane_image(p_plane, l.plane, w);
  l.bounded = w > 0.0 && std::abs(l.at.x) <= bound.x && std::abs(l.at.y) <= bound.y;
  return l;
}

// The homogeneous image (Y, W) of a plane-frame point x, back_project's
// p + (x - p) (-p.z) / (x.z - p.z) before the division: linear in x, so a
// segment's image is the segment between its ends' (W > 0 in front of p).
inline glm::dvec3 homogeneous_lift(const glm::dvec3& p_plane, const glm::dvec3& x) {
  const double w = x.z - p_plane.z;
  return {glm::dvec2(p_plane) * w + (glm::dvec2(x) - glm::dvec2(p_plane)) * -p_plane.z, w};
}

// Signed distances of a homogeneous image h to the bound's four sides
// (|Y| <= bound W, which also keeps W >= 0): >= 0 inside.
inline std::array<double, 4> bound_sides(const glm::dvec3& h, const glm::dvec2& bound) {
  return {bound.x * h.z - h.x, bound.x * h.z + h.x, bound.y * h.z - h.y, bound.y * h.z + h.y};
}

// The contour edge a -> b back-projected: the part of the segment between
// its lifted ends that lies in front of p and is imaged within `bound`,
// clipped in homogeneous coordinates (Liang-Barsky); false where none is.
// The same radial integral as the whole edge's where the edge is in front
// of p (the parts beyond the bound lie outside the light and add nothing,
// core/radial_integration.h), and the parts behind p's plane, which occlude
// nothing, are left out. A bounded end keeps its image to the bit (the
// chain sums rely on two edges lifting a shared vertex alike), also where
// it lies beyond the bound: the edge from it to the clipped end follows
// the same line, and its part beyond the bound adds nothing.
inline bool bounded_edge(const glm::dvec3& p_plane, const LiftedPoint& a, const LiftedPoint& b,
                         const glm::dvec2& bound, glm::dvec2& ya, glm::dvec2& yb) {
  if (a.bounded && b.bounded) {
    ya = a.at;
    yb = b.at;
    return true;
  }
  const glm::dvec3 ha = homogeneous_lift(p_plane, a.plane), hb = homogeneous_lift(p_plane, b.plane);
  const std::array<double, 4> fa = bound_sides(ha, bound), fb = bound_sides(hb, bound);
  double t0 = 0.0, t1 = 1.0;
  for (size_t k = 0; k < 4; ++k) {
    if (fa[k] < 0.0 && fb[k] < 0.0) return false;
    if (fa[k] < 0.0) t0 = std::max(t0, fa[k] / (fa[k] - fb[k]));
    else if (fb[k] < 0.0) t1 = std::min(t1, fa[k] / (fa[k] - fb[k]));
  }
  if (!(t0 < t1)) return false;
  const glm::dvec3 ca = ha + t0 * (hb - ha), cb = ha + t1 * (hb - ha);
  if (!(ca.z > 0.0 && cb.z > 0.0)) return false;  // the segment through p itself
  ya = a.bounded ? a.at : glm::dvec2(ca) / ca.z;
  yb = b.bounded ? b.at : glm::dvec2(cb) / cb.z;
  return true;
}

// A convex polygon of plane-frame points (GBP06's texel) back-projected
// within `bound` in homogeneous coordinates (Sutherland-Hodgman against the
// bound's four sides), into `out`; as bounded_edge, the same measure inside
// the light, its part behind p's plane left out.
inline void bounded_polygon(const glm::dvec3& p_plane, std::span<const glm::dvec3> corners,
                            const glm::dvec2& bound, ClipPolygon& out) {
  std::array<glm::dvec3, kMaxClipVertices> in{}, next{};
  size_t n = 0;
  for (const glm::dvec3& c : corners)
    if (n < in.size()) in[n++] = homogeneous_lift(p_plane, c);
  for (size_t k = 0; k < 4 && n > 0; ++k) {
    size_t m = 0;
    for (size_t i = 0; i < n; ++i) {
      const glm::dvec3 &a = in[i], &b = in[(i + 1) % n];
      const double da = bound_sides(a, bound)[k], db = bound_sides(b, bound)[k];
      if (da >= 0.0 && m < next.size()) next[m++] = a;
      if ((da >= 0.0) != (db >= 0.0) && m < next.size()) next[m++] = a + (da / (da - db)) * (b - a);
    }
    n = m;
    in = next;
  }
  out.n = 0;
  for (size_t i = 0; i < n; ++i)
    if (in[i].z > 0.0) out.push(glm::dvec2(in[i]) / in[i].z);
}

// floor(x) clamped to [lo, hi] (NaN gives lo), converted to int only once
// in range: kernel boxes can be far wider than any map (eq. 1's 1 / z_min),
// and their texel ranges are clamped to it before they become indices.
inline int floor_clamped(double x, int lo, int hi) {
  if (!(x > double(lo))) return lo;
  if (!(x < double(hi))) return hi;
  const int i = int(x);  // truncates toward 0
  return i - int(x < double(i));
}
inline int ceil_clamped(double x, int lo, int hi) { return -floor_clamped(-x, -hi, -lo); }

// The samples [lo, hi] that the walk reads for the kernel of half size h
// around c (texels): contour_visibility's block range, block i holding
// samples i and i + 1.
std::pair<glm::ivec2, glm::ivec2> kernel_samples(int n, glm::dvec2 c, glm::dvec2 h);

// 2^-l exactly, for 0 <= l < 1023: the exponent field set, no division.
inline double inverse_power_of_two(int l) { return std::bit_cast<double>(std::uint64_t(1023 - l) << 52); }

// floor(log2(w)) clamped to [0, top] (eq. 2's level), from the exponent
// bits of max(w, 1): as std::ilogb, inf gives top and NaN 0.
inline int kernel_level(double w, int top) {
  const double m = std::max(w, 1.0);
  if (!(m < std::numeric_limits<double>::infinity())) return m == m ? top : 0;
  return std::min(int(std::bit_cast<std::uint64_t>(m) >> 52) - 1023, top);
}

struct KernelBox {
  glm::dvec2 centre, half;  // texel units
};

// Eq. (1)'s kernel at receiver r for any z_min, with the terms that do not
// depend on z_min computed once (classify() refines z_min up to
// ASSM_KERNEL_REFINEMENTS times per pixel). Evaluated in kernel_width's
// order, so the half widths are its bits.
class KernelSizer {
 public:
  // A receiver's own terms.
  struct Terms {
    glm::dvec2 centre{0.0};  // p' in texels
    double zp = 0.0, inv_zp = 0.0, half_scale = 0.0;
  };

  KernelSizer(const ShadowMapData& sm, const LightShape& light, const Receiver& r) : KernelSizer(sm, light) {
    own_ = {sm.image_coordinates(r.p), -r.p.z, 1.0 / -r.p.z, 0.5 * r.kernel_scale};
  }
  // The map's and light's terms only, for the two-argument half().
  KernelSizer(const ShadowMapData& sm, const LightShape& light)
      : per_depth_(2.0 * light.half_extent.x * sm.resolution / (2.0 * sm.tan_half),
                   2.0 * light.half_extent.y * sm.resolution / (2.0 * sm.tan_half)),
        orthographic_(sm.orthographic) {}
  glm::dvec2 centre() const { return own_.centre; }
  glm::dvec2 half(double z_min) const { return half(z_min, own_); }
  KernelBox box(double z_min) const { return {own_.centre, half(z_min)}; }

  // The half widths for other terms t (KernelGroup's): no smaller, rounding
  // included, for a larger zp or half_scale, a smaller inv_zp or a smaller
  // z_min.
  glm::dvec2 half(double z_min, const Terms& t) const {
    const double depth = orthographic_ ? t.zp - z_min : 1.0 / z_min - t.inv_zp;
    return {t.half_scale * (per_depth_.x * depth), t.half_scale * (per_depth_.y * depth)};
  }

 private:
  Terms own_;
  glm::dvec2 per_depth_;
  bool orthographic_;
};

inline KernelBox kernel_box(const ShadowMapData& sm, const LightShape& light, const Receiver& r, double z_min) {
  return KernelSizer(sm, light, r).box(z_min);
}

}  // namespace assm::detail
