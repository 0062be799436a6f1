#pragma once
// Unshadowed irradiance from a polygonal Lambertian emitter (Lambert's
// polygon formula), clipped to the receiver's horizon. The same formula is in
// native/shaders/lighting.glsl; this one is the CPU reference for tests and for
// the CPU visibility reference of later stages.
#include <glm/vec3.hpp>

#include <cmath>
#include <span>

namespace assm {

// Largest polygon handled: area-light shapes are at most kEllipseVertices
// corners; clipping to the horizon adds at most one.
inline constexpr int kMaxPolygonVertices = 24;

// Lambert's edge factor: the angle atan2(s, c) between two directions, over
// s = |a x b| (c = a . b), s > 0, from s^2. A contour edge subtends a small
// angle (a texel of the map seen from the receiver), so below 1/16 rad the
// series atan(x) / x = 1 - x^2/3 + x^4/5 - ... to x^12 (relative error
// under x^14/15 < 1e-18, within rounding) replaces the libm call; it reads
// only x^2, so the walk's edge terms (core/chain_integral.cpp), which
// nearly all take it, need no square root.
inline double angle_over_sine_squared(double s2, double c) {
  if (c > 0.0 && s2 < 0.00390625 * c * c) {  // s < c / 16
    const double x2 = s2 / (c * c);
    return (1.0 + x2 * (-1.0 / 3.0 + x2 * (1.0 / 5.0 + x2 * (-1.0 / 7.0 + x2 * (1.0 / 9.0 + x2 * (-1.0 / 11.0 + x2 / 13.0)))))) / c;
  }
  const double s = std::sqrt(s2);
  return std::atan2(s, c) / s;
}

// Projected solid angle (sr) of the polygon `vertices` (world space, planar,
// convex, any winding) seen from point p with unit normal n. Irradiance from
// a constant radiance L is L times this value. The polygon is clipped to the
// half-space n.(x - p) >= 0 first, so parts below the horizon do not count.
double polygon_projected_solid_angle(std::span<const glm::dvec3> vertices,
                                     const glm::dvec3& p, const glm::dvec3& n);

// Clips the polygon (relative to p) to n.x >= 0 (Sutherland-Hodgman, one
// plane). Returns the number of output vertices written to out.
int clip_polygon_to_horizon(std::span<const glm::dvec3> in, const glm::dvec3& n,
                            std::span<glm::dvec3> out);

}  // namespace assm
