#pragma once
// Unshadowed irradiance from a polygonal Lambertian emitter (Lambert's
// polygon formula), clipped to the receiver's horizon. The same formula is in
// native/shaders/lighting.glsl; this one is the CPU reference for tests and for
// the CPU visibility reference of later stages.
#include <glm/vec3.hpp>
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

// Clips the polygon (relative to p) to n.x >= 0 (Sutherland-Hodgman, one
// plane). Returns the number of output vertices written to out.
int clip_polygon_to_horizon(std::span<const glm::dvec3> in, const glm::dvec3& n,
                            std::span<glm::dvec3> out);

}  // namespace assm
