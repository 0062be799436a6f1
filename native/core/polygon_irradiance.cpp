#include "core/polygon_irradiance.h"

#include "core/lambert_sum.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace assm {

int clip_polygon_to_horizon(std::span<const glm::dvec3> in, const glm::dvec3& n,
                            std::span<glm::dvec3> out) {
  const size_t count = in.size();
  if (count == 0) return 0;
  int written = 0;
  // Each vertex's side once: b's is the next a's.
  const double d0 = glm::dot(n, in[0]);
  double da = d0;
  for (size_t i = 0; i < count; ++i) {
    const glm::dvec3& a = in[i];
    const bool last = i + 1 == count;
    const glm::dvec3& b = in[last ? 0 : i + 1];
    const double db = last ? d0 : glm::dot(n, b);
    if (da >= 0.0) out[static_cast<size_t>(written++)] = a;
    if ((da >= 0.0) != (db >= 0.0)) {
      const double s = da / (da - db);
      out[static_cast<size_t>(written++)] = a + s * (b - a);
    }
    da = db;
  }
  return written;
}

double polygon_projected_solid_angle(std::span<const glm::dvec3> vertices,
                                     const glm::dvec3& p, const glm::dvec3& n) {
  if (vertices.size() + 1 > static_cast<size_t>(kMaxPolygonVertices))
    throw std::invalid_argument("polygon has too many vertices");
  // Room to close each array for lambert_polygon_sum (v[m] = v[0] and a
  // tail of copies, so that its last vector reads defined values); written
  // before read: no zeroing per call.
  constexpr size_t kRoom = size_t(kMaxPolygonVertices) + size_t(kLambertLanes) + 1;
  const auto close = [](glm::dvec3* v, int m) { std::fill_n(v + m, kLambertLanes + 1, v[0]); };
  std::array<glm::dvec3, kRoom> rel;
  bool above = true;  // the whole polygon above the horizon (most receivers): nothing to clip
  for (size_t i = 0; i < vertices.size(); ++i) {
    rel[i] = vertices[i] - p;
    above = above && glm::dot(n, rel[i]) >= 0.0;
  }
  std::array<glm::dvec3, kRoom> clipped;
  const int m = above ? int(vertices.size())
                      : clip_polygon_to_horizon(std::span(rel.data(), vertices.size()), n, clipped);
  if (m < 3) return 0.0;
  glm::dvec3* poly = above ? rel.data() : clipped.data();
  close(poly, m);
  // Lambert: E/L = 1/2 * sum_i theta_i * (n . Gamma_i), Gamma_i the unit
  // normal of the plane through the eye and edge i, theta_i the edge's
  // angle (core/lambert_sum.h), the edges a vector at a time; an edge in
  // line with the receiver is left out, as push() does.
  static_assert(kMaxPolygonVertices <= kMaxLambertEdges);
  double sum = 0.0;
  if (!lambert_polygon_sum(poly, m, n, sum)) {
    LambertEdges edges;
    for (int i = 0; i < m; ++i) edges.push(poly[i], poly[i + 1 < m ? i + 1 : 0], n);
    sum = lambert_sum(edges);
  }
  return 0.5 * std::abs(sum);
}

}  // namespace assm
