#pragma once
// Terms shared by the CPU visibility of section 4 (soft_visibility.cpp), of
// section 5.1 (adaptive_visibility.cpp) and of the baselines
// (baselines.cpp); not part of the core's interface.
#include "core/soft_visibility.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <limits>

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
inline glm::dvec2 back_project(const Receiver& r, const glm::dvec3& p_plane, const glm::dvec3& x_light) {
  const glm::dvec3 x = r.to_plane(x_light);
  const double k = -p_plane.z / (x.z - p_plane.z);
  return glm::dvec2(p_plane) + (glm::dvec2(x) - glm::dvec2(p_plane)) * k;
}
inline glm::dvec2 back_project(const Receiver& r, const glm::dvec3& x_light) {
  return back_project(r, r.to_plane(r.p), x_light);
}

// ShadowMapData's sample_position and image_coordinates for a map of the
// given resolution and frustum (a level of the HSM, whose depths are not
// copied into a ShadowMapData).
inline glm::dvec3 map_sample_position(int resolution, double tan_half, bool orthographic, int i, int j, double z) {
  const double x = (i + 0.5) / resolution * 2.0 - 1.0, y = (j + 0.5) / resolution * 2.0 - 1.0;
  const double s = orthographic ? 1.0 : z;
  return {x * tan_half * s, y * tan_half * s, -z};
}
inline glm::dvec2 map_image_coordinates(int resolution, double tan_half, bool orthographic, const glm::dvec3& p) {
  const double z = orthographic ? 1.0 : -p.z;
  return {(p.x / (tan_half * z) + 1.0) * 0.5 * resolution, (p.y / (tan_half * z) + 1.0) * 0.5 * resolution};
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
  KernelSizer(const ShadowMapData& sm, const LightShape& light, const Receiver& r)
      : centre_(sm.image_coordinates(r.p)),
        per_depth_(2.0 * light.half_extent.x * sm.resolution / (2.0 * sm.tan_half),
                   2.0 * light.half_extent.y * sm.resolution / (2.0 * sm.tan_half)),
        zp_(-r.p.z), inv_zp_(1.0 / zp_), half_scale_(0.5 * r.kernel_scale), orthographic_(sm.orthographic) {}
  glm::dvec2 centre() const { return centre_; }
  glm::dvec2 half(double z_min) const {
    const double depth = orthographic_ ? zp_ - z_min : 1.0 / z_min - inv_zp_;
    return {half_scale_ * (per_depth_.x * depth), half_scale_ * (per_depth_.y * depth)};
  }
  KernelBox box(double z_min) const { return {centre_, half(z_min)}; }

 private:
  glm::dvec2 centre_, per_depth_;
  double zp_, inv_zp_, half_scale_;
  bool orthographic_;
};

inline KernelBox kernel_box(const ShadowMapData& sm, const LightShape& light, const Receiver& r, double z_min) {
  return KernelSizer(sm, light, r).box(z_min);
}

}  // namespace assm::detail
