#pragma once
// Radial area integration of section 4.2 on the light plane (light space,
// light centre at the origin, the light a convex counter-clockwise polygon
// containing it).
//
// An occluder contour edge A -> B (occluder on its right), back-projected
// onto the light plane, changes the visible measure by
//     measure(T) - measure(W)
// where T is the triangle (centre, A, B) clipped to the light and W the
// light's wedge between the rays through A and B: along every ray from the
// centre, entering an occluder removes the rest of the ray inside the light
// and leaving one gives it back. Starting from the full light when the
// centre is visible (else from nothing), the sum over a contour is the
// visible measure; edges outside the light add nothing, so contours cut at
// the kernel's border are handled.
//
// The measure is either the plain area (the paper: visibility is the
// unoccluded fraction of the light's area) or the irradiance-weighted one:
// the signed projected solid angle seen from the receiver (Lambert's polygon
// formula, additive over polygons), so visibility times the unshadowed
// irradiance is exact for the visible part of the light.
#include "shaders/gpu_types.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <span>
#include <vector>

namespace assm {

// A polygon of at most N vertices held in place, so that the per-edge work
// of section 4.2 allocates nothing (the CPU backend runs it per pixel).
template <size_t N>
struct FixedPolygon {
  std::array<glm::dvec2, N> v;  // the first n hold the polygon (not zeroed: this is per edge)
  size_t n = 0;
  void push(const glm::dvec2& p) {
    if (n < N) v[n++] = p;
  }
  std::span<const glm::dvec2> span() const { return {v.data(), n}; }
};
// A triangle clipped to a light of ASSM_MAX_LIGHT_VERTICES corners, a wedge,
// or a round light's sliver of kMaxSliverArc + 3 points all fit.
inline constexpr size_t kMaxClipVertices = 32;
using ClipPolygon = FixedPolygon<kMaxClipVertices>;

enum class Integral { Area = 0, Weighted = 1 };

// The chords of a round light's measure, as the GLSL's.
inline constexpr int kMaxRoundSegments = ASSM_ROUND_SEGMENTS;

struct LightPlaneMeasure {
  Integral integral = Integral::Weighted;
  glm::dvec3 receiver{0.0};  // light space (the light plane is z = 0)
  glm::dvec3 normal{0.0, 0.0, 1.0};
  // The irradiance measure counts only the part of a polygon above the
  // receiver's facet plane too, where the facet differs from `normal`
  // (Receiver::facet, in the plane's frame); 0: no facet plane.
  glm::dvec3 facet{0.0};
  // Signed measure of a light-plane polygon (positive counter-clockwise).
  double operator()(std::span<const glm::dvec2> polygon) const;

  // The Weighted measure of a polygon given relative to the receiver (its
  // vertices minus `receiver`; clipping may overwrite them).
  struct RelativePolygon {
    static constexpr int kMaxVertices = 2 * kMaxRoundSegments - 2;  // room for two clips
    std::array<glm::dvec3, 2 * kMaxRoundSegments + 8> v;  // and for lambert_polygon_sum's tail (not zeroed)
    size_t n = 0;
  };
  double lambert_measure(RelativePolygon& rel) const;
};

// Signed shoelace area.
double signed_area(std::span<const glm::dvec2> polygon);

// Clips `polygon` to the convex counter-clockwise `clip` (Sutherland-Hodgman).
std::vector<glm::dvec2> clip_to_convex(std::span<const glm::dvec2> polygon,
                                       std::span<const glm::dvec2> clip);
// The same into `out`, without allocating (at most kMaxClipVertices kept).
void clip_to_convex(std::span<const glm::dvec2> polygon, std::span<const glm::dvec2> clip, ClipPolygon& out);

// Clips the convex `in` to the half-plane cross(e, x - p) >= 0 into `out`.
void clip_half_plane(const ClipPolygon& in, const glm::dvec2& p, const glm::dvec2& e, ClipPolygon& out);

// The light's wedge between the rays from the origin through a and b (the
// shorter way round), as a polygon: origin, border points, corners between.
std::vector<glm::dvec2> light_wedge(const glm::dvec2& a, const glm::dvec2& b,
                                    std::span<const glm::dvec2> light);
void light_wedge(const glm::dvec2& a, const glm::dvec2& b, std::span<const glm::dvec2> light, ClipPolygon& out);

// Whether the segment a-b misses the convex light (separating axes).
bool segment_misses_light(const glm::dvec2& a, const glm::dvec2& b, std::span<const glm::dvec2> light);

// measure(T) - measure(W) for the back-projected edge a -> b.
double edge_contribution(const glm::dvec2& a, const glm::dvec2& b,
                         std::span<const glm::dvec2> light, const LightPlaneMeasure& measure);

// Round lights (disk, ellipse, sphere, sun): the ellipse of semi-axes
// `axes` around the origin, exactly. The map x / axes to the unit disk keeps
// area ratios, and there the part of T inside the disk minus the wedge has a
// closed form edge by edge: for the part p -> q of the edge inside the disk,
// (cross(p, q) - angle(p, q)) / 2. The irradiance-weighted measure sums
// Lambert's terms over that sliver, its arc as short chords (native/shaders
// /soft_visibility.glsl does the same).
inline constexpr int kMaxSliverArc = 21;      // the GLSL's MAXC - 5
double round_light_measure(const glm::dvec2& axes, const LightPlaneMeasure& measure);
double round_edge_contribution(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& axes,
                               const LightPlaneMeasure& measure);
// The ellipse as a polygon of `segments` vertices on it (for the full Lambert sum).
std::vector<glm::dvec2> ellipse_polygon(const glm::dvec2& axes, int segments);

}  // namespace assm
