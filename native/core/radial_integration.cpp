#include "core/radial_integration.h"

#include "core/lambert_sum.h"
#include "core/polygon_irradiance.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace assm {
namespace {

double cross2(const glm::dvec2& u, const glm::dvec2& v) { return u.x * v.y - u.y * v.x; }

// Distance along unit direction d from the origin to the light's border, and
// the index of the border edge hit.
double border_distance(const glm::dvec2& d, std::span<const glm::dvec2> light, size_t& edge) {
  double best = 1e300;
  for (size_t i = 0; i < light.size(); ++i) {
    const glm::dvec2 p = light[i], q = light[(i + 1) % light.size()];
    const glm::dvec2 e = q - p;
    const double denom = cross2(d, e);
    if (std::abs(denom) < 1e-300) continue;
    // origin + s d = p + u e  ->  s = cross(p, e) / cross(d, e)
    const double s = cross2(p, e) / denom;
    const double u = cross2(p, d) / denom;
    if (s > 0.0 && u >= -1e-12 && u <= 1.0 + 1e-12 && s < best) {
      best = s;
      edge = i;
    }
  }
  return best;
}

}  // namespace

double signed_area(std::span<const glm::dvec2> polygon) {
  double sum = 0.0;
  for (size_t i = 0; i < polygon.size(); ++i) sum += cross2(polygon[i], polygon[(i + 1) % polygon.size()]);
  return 0.5 * sum;
}

double LightPlaneMeasure::operator()(std::span<const glm::dvec2> polygon) const {
  if (polygon.size() < 3) return 0.0;
  if (integral == Integral::Area) return signed_area(polygon);
  RelativePolygon rel;
  rel.n = std::min(polygon.size(), size_t(RelativePolygon::kMaxVertices));
  for (size_t i = 0; i < rel.n; ++i) rel.v[i] = glm::dvec3(polygon[i], 0.0) - receiver;
  return lambert_measure(rel);
}

double LightPlaneMeasure::lambert_measure(RelativePolygon& rel) const {
  // Signed Lambert sum: positive for a counter-clockwise polygon above a
  // receiver that faces it; clipped to the receiver's horizon first. Where
  // every vertex is above it (most receivers) the clip would copy them in
  // order: they are summed as they are.
  const int n = int(rel.n);
  if (n == 0) return 0.0;
  // Each array closed for lambert_polygon_sum: v[m] = v[0], and a tail of
  // copies so that its last vector reads defined values.
  const auto close = [](glm::dvec3* v, int m) { std::fill_n(v + m, kLambertLanes + 1, v[0]); };
  close(rel.v.data(), n);
  std::array<glm::dvec3, std::tuple_size_v<decltype(rel.v)>> clipped;  // written before read: no zeroing per call
  glm::dvec3* kept = rel.v.data();
  int m = n;
  if (!all_above(rel.v.data(), n, normal)) {
    m = clip_polygon_to_horizon(std::span(rel.v.data(), rel.n), normal, clipped);
    kept = clipped.data();
  }
  if (facet != glm::dvec3(0.0)) {  // and to the facet's plane (each clip adds at most one vertex)
    if (kept != rel.v.data()) std::copy_n(kept, m, rel.v.begin());
    m = clip_polygon_to_horizon(std::span(rel.v.data(), size_t(m)), facet, clipped);
    kept = clipped.data();
  }
  if (m == 0) return 0.0;
  if (kept != rel.v.data()) close(kept, m);
  double sum = 0.0;
  if (!lambert_polygon_sum(kept, m, normal, sum)) {  // an edge in line with the receiver: left out
    static_assert(RelativePolygon::kMaxVertices + 2 <= kMaxLambertEdges);
    LambertEdges edges;
    for (int i = 0; i < m; ++i) edges.push(kept[i], kept[i + 1], normal);
    sum = lambert_sum(edges);
  }
  return 0.5 * sum;
}

void clip_half_plane(const ClipPolygon& in, const glm::dvec2& p, const glm::dvec2& e, ClipPolygon& out) {
  out.n = 0;
  for (size_t k = 0; k < in.n; ++k) {
    const glm::dvec2 a = in.v[k], b = in.v[(k + 1) % in.n];
    const double da = cross2(e, a - p), db = cross2(e, b - p);  // >= 0: inside
    if (da >= 0.0) out.push(a);
    if ((da >= 0.0) != (db >= 0.0)) out.push(a + (da / (da - db)) * (b - a));
  }
}

void clip_to_convex(std::span<const glm::dvec2> polygon, std::span<const glm::dvec2> clip, ClipPolygon& out) {
  ClipPolygon tmp;
  ClipPolygon* cur = &out;
  ClipPolygon* next = &tmp;
  // Start in `out` or `tmp` so that the last clip edge writes `out`.
  if (clip.size() % 2 == 1) std::swap(cur, next);
  cur->n = 0;
  for (const glm::dvec2& p : polygon) cur->push(p);
  for (size_t i = 0; i < clip.size(); ++i) {
    next->n = 0;
    if (cur->n > 0) {
      const glm::dvec2 p = clip[i], e = clip[(i + 1) % clip.size()] - p;
      for (size_t k = 0; k < cur->n; ++k) {
        const glm::dvec2 a = cur->v[k], b = cur->v[(k + 1) % cur->n];
        const double da = cross2(e, a - p), db = cross2(e, b - p);  // >= 0: inside
        if (da >= 0.0) next->push(a);
        if ((da >= 0.0) != (db >= 0.0)) next->push(a + (da / (da - db)) * (b - a));
      }
    }
    std::swap(cur, next);
  }
}

std::vector<glm::dvec2> clip_to_convex(std::span<const glm::dvec2> polygon,
                                       std::span<const glm::dvec2> clip) {
  ClipPolygon out;
  clip_to_convex(polygon, clip, out);
  return {out.span().begin(), out.span().end()};
}

void light_wedge(const glm::dvec2& a, const glm::dvec2& b, std::span<const glm::dvec2> light, ClipPolygon& w) {
  w.n = 0;
  const double la = glm::length(a), lb = glm::length(b);
  if (la < 1e-300 || lb < 1e-300) return;
  const glm::dvec2 da = a / la, db = b / lb;
  const double sweep = cross2(da, db);
  size_t ea = 0, eb = 0;
  const double ra = border_distance(da, light, ea);
  const double rb = border_distance(db, light, eb);
  w.push({0.0, 0.0});
  w.push(ra * da);
  const size_t n = light.size();
  if (sweep > 0.0) {
    for (size_t k = (ea + 1) % n; ea != eb; k = (k + 1) % n) {  // corners ea+1 .. eb
      w.push(light[k]);
      if (k == eb) break;
    }
  } else if (sweep < 0.0) {
    for (size_t k = ea; ea != eb; k = (k + n - 1) % n) {  // corners ea .. eb+1
      w.push(light[k]);
      if (k == (eb + 1) % n) break;
    }
  }
  w.push(rb * db);
}

std::vector<glm::dvec2> light_wedge(const glm::dvec2& a, const glm::dvec2& b,
                                    std::span<const glm::dvec2> light) {
  ClipPolygon w;
  light_wedge(a, b, light, w);
  return {w.span().begin(), w.span().end()};
}

bool segment_misses_light(const glm::dvec2& a, const glm::dvec2& b, std::span<const glm::dvec2> light) {
  const size_t n = light.size();
  for (size_t i = 0; i < n; ++i) {
    const glm::dvec2 p = light[i], e = light[(i + 1) % n] - p;
    if (cross2(e, a - p) < 0.0 && cross2(e, b - p) < 0.0) return true;
  }
  bool left = false, right = false;
  for (const glm::dvec2& v : light) {
    const double c = cross2(b - a, v - a);
    left = left || c > 0.0;
    right = right || c < 0.0;
  }
  return !(left && right);
}

double edge_contribution(const glm::dvec2& a, const glm::dvec2& b,
                         std::span<const glm::dvec2> light, const LightPlaneMeasure& measure) {
  const double sweep = cross2(a, b);
  if (std::abs(sweep) < 1e-300) return 0.0;  // the edge points at the centre
  // A segment outside the light leaves T = W: it adds exactly nothing.
  if (segment_misses_light(a, b, light)) return 0.0;
  // T lies in W, and W \ T is the light clipped to the wedge's two rays and
  // to the far side of the edge's line: convex, so one clip of the light by
  // three half-planes and one measure (half the Lambert terms of measuring
  // T and W apart). Half-planes keep cross(e, x - p) >= 0.
  const double s = sweep > 0.0 ? 1.0 : -1.0;
  ClipPolygon r, tmp;
  r.n = 0;
  for (const glm::dvec2& v : light) r.push(v);
  clip_half_plane(r, glm::dvec2(0.0), s * a, tmp);
  clip_half_plane(tmp, glm::dvec2(0.0), -s * b, r);
  clip_half_plane(r, a, s * (a - b), tmp);
  // W \ T is counter-clockwise; T - W with W's orientation (that of a -> b).
  return -s * measure(tmp.span());
}

std::vector<glm::dvec2> ellipse_polygon(const glm::dvec2& axes, int segments) {
  std::vector<glm::dvec2> out;
  for (int k = 0; k < segments; ++k) {
    // float angles, as the GLSL walks them (k = 1..segments ends where 0 starts)
    const double t = 2.0 * M_PI * double(k) / double(segments);
    out.emplace_back(axes.x * std::cos(t), axes.y * std::sin(t));
  }
  return out;
}

double round_light_measure(const glm::dvec2& axes, const LightPlaneMeasure& m) {
  if (m.integral == Integral::Area) return M_PI * axes.x * axes.y;
  // The polygon scaled to the ellipse's area (as the GLSL does).
  // Its unit circle, computed once (the per-pixel cost was its sines).
  static const std::array<glm::dvec2, kMaxRoundSegments> circle = [] {
    const double n = kMaxRoundSegments, k = std::sqrt(2.0 * M_PI / (n * std::sin(2.0 * M_PI / n)));
    std::array<glm::dvec2, kMaxRoundSegments> c;
    for (int i = 0; i < kMaxRoundSegments; ++i) {
      const double t = 2.0 * M_PI * double(i) / double(kMaxRoundSegments);
      c[size_t(i)] = {k * std::cos(t), k * std::sin(t)};
    }
    return c;
  }();
  LightPlaneMeasure::RelativePolygon rel;
  rel.n = circle.size();
  for (size_t i = 0; i < rel.n; ++i) rel.v[i] = glm::dvec3(circle[i] * axes, 0.0) - m.receiver;
  return m.lambert_measure(rel);
}

double round_edge_contribution(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& axes,
                               const LightPlaneMeasure& m) {
  const glm::dvec2 A = a / axes, d = b / axes - A;
  const double qa = glm::dot(d, d), qb = 2.0 * glm::dot(A, d), qc = glm::dot(A, A) - 1.0;
  const double disc = qb * qb - 4.0 * qa * qc;
  if (!(qa > 1e-30) || !(disc > 0.0)) return 0.0;
  const double r = std::sqrt(disc);
  const double s0 = std::max(0.0, (-qb - r) / (2.0 * qa)), s1 = std::min(1.0, (-qb + r) / (2.0 * qa));
  if (!(s1 > s0)) return 0.0;
  const glm::dvec2 p = A + s0 * d, q = A + s1 * d;  // in the unit disk
  // An edge in line with the centre adds nothing (as for polygon lights).
  if (std::abs(cross2(A, A + d)) < 1e-12 * glm::length(A) * glm::length(A + d)) return 0.0;
  const double sweep = std::atan2(cross2(p, q), glm::dot(p, q));
  if (m.integral == Integral::Area) return axes.x * axes.y * 0.5 * (cross2(p, q) - sweep);
  if (glm::length(p) < 1e-12 || glm::length(q) < 1e-12) return 0.0;
  // Lambert over the sliver: chord p -> q, then q's rim point back along the
  // arc to p's (as many edges as the GLSL, which bounds them by its arrays).
  const int k = std::clamp(int(std::ceil(std::abs(sweep) / (2.0 * M_PI / kMaxRoundSegments))), 1, kMaxSliverArc);
  const double tq = std::atan2(q.y, q.x);
  ClipPolygon sliver;
  sliver.push(p * axes);
  sliver.push(q * axes);
  for (int i = 0; i <= k; ++i) {
    const double t = tq - sweep * double(i) / double(k);
    sliver.push({std::cos(t) * axes.x, std::sin(t) * axes.y});
  }
  return m(sliver.span());
}

}  // namespace assm
