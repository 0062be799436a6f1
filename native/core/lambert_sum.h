#pragma once
// Lambert's polygon formula summed over a polygon's edges in SIMD: for edge
// i from a to b (relative to the receiver), s = |a x b|, c = a . b and
// w = n . (a x b), the term is atan2(s, c) / s * w (the edge's angle times
// the cosine of its plane's normal, without normalising either vector).
// The shading's polygons and the light's measure on the contour walk's light
// plane subtend wide angles, where libm's atan2 was most of their cost; the
// edges of one polygon go through Highway's atan a vector at a time (3 ulp,
// dispatched at run time to the widest target the CPU has; the last bits
// follow the target's fused multiply-adds, and nothing is decided on them:
// these sums are irradiances, continuous in the scene). The contour's own
// edges subtend about a texel and keep angle_over_sine_squared's series.
#include <glm/vec3.hpp>

#include <array>

namespace assm {

// Room for a polygon of kMaxLambertEdges edges, rounded up to whole vectors.
// The largest is LightPlaneMeasure's clipped round light (radial_integration.cpp).
inline constexpr int kMaxLambertEdges = 128;
inline constexpr int kLambertLanes = 4;

struct LambertEdges {
  alignas(32) std::array<double, kMaxLambertEdges> s, c, w;
  int n = 0;

  // Adds the edge from a to b; an edge in line with the receiver adds nothing.
  void push(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& normal);
};

// sum_i atan2(s_i, c_i) / s_i * w_i over the edges pushed.
double lambert_sum(LambertEdges& edges);

}  // namespace assm
