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

// Projected solid angle (sr) of the polygon `vertices` (world space, planar,
// convex, any winding) seen from point p with unit normal n. Irradiance from
// a constant radiance L is L times this value. The polygon is clipped to the
// half-space n.(x - p) >= 0 first, so parts below the horizon do not count.
double polygon_projected_solid_angle(std::span<const glm::dvec3> vertices,
                                     const glm::dvec3& p, const glm::dvec3& n);

// The angle between two vectors from |a x b| = s >= 0 and a . b = c:
// atan2(s, c), in a few multiplications where it is small (Lambert's terms
// of the short contour edges of section 4.2, the CPU visibility's most
// frequent call). Below tan = 0.2 the odd series to t^17 is within 2e-14
// of it relative (the first omitted term, t^19 / 19, bounds the error of
// an alternating series).
inline double subtended_angle(double s, double c) {
  if (c > 0.0 && s <= 0.2 * c) {
    const double t = s / c, t2 = t * t;
    double p = 1.0 / 17.0;
    for (const double k : {15.0, 13.0, 11.0, 9.0, 7.0, 5.0, 3.0}) p = 1.0 / k - t2 * p;
    return t * (1.0 - t2 * p);
  }
  return std::atan2(s, c);
}

// Clips the polygon (relative to p) to n.x >= 0 (Sutherland-Hodgman, one
// plane). Returns the number of output vertices written to out.
int clip_polygon_to_horizon(std::span<const glm::dvec3> in, const glm::dvec3& n,
                            std::span<glm::dvec3> out);

}  // namespace assm
