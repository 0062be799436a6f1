#include "core/chain_integral.h"
#include "core/polygon_irradiance.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace assm {
namespace {

double cross2(const glm::dvec2& u, const glm::dvec2& v) { return u.x * v.y - u.y * v.x; }

}  // namespace

bool clip_to_measure(std::span<const glm::dvec2> light, const LightPlaneMeasure& m, double margin, ClipPolygon& out) {
  if (m.integral != Integral::Weighted || light.size() + 2 > kMaxClipVertices) return false;
  // Where the plane of normal f through the receiver q meets the light
  // plane: a point x of it is above where f.x x.x + f.y x.y > f.q.
  const auto cuts = [&](const glm::dvec3& f) {
    for (const glm::dvec2& v : light)
      if (!(f.x * v.x + f.y * v.y - glm::dot(f, m.receiver) > 0.0)) return true;
    return false;
  };
  const bool facet = m.facet != glm::dvec3(0.0), horizon = cuts(m.normal);
  if (!facet && !horizon) return false;
  ClipPolygon in, tmp;
  for (const glm::dvec2& v : light) in.push(v);
  // clip_half_plane keeps cross(e, x - p) >= 0, that is f.(x - p) >= 0.
  const auto clip = [&](const glm::dvec3& normal, const ClipPolygon& from, ClipPolygon& to) {
    const glm::dvec2 f(normal);
    const double c = glm::dot(normal, m.receiver), len = glm::length(f);
    if (!(len > 0.0) || !(-c / len > margin)) return false;  // the centre is not well above the plane
    clip_half_plane(from, f * (c / (len * len)), glm::dvec2(f.y, -f.x), to);
    return to.n >= 3;
  };
  if (facet && horizon) return clip(m.facet, in, tmp) && clip(m.normal, tmp, out);
  return clip(facet ? m.facet : m.normal, in, out);
}

ChainIntegral::ChainIntegral(std::span<const glm::dvec2> light, const LightPlaneMeasure& measure, bool clipped)
    : light_(light), measure_(measure) {
  const size_t n = light.size();
  if (n < 3 || n > kMaxCorners || measure.facet != glm::dvec3(0.0)) return;  // a facet plane clips the light
  if (measure.integral == Integral::Weighted && !clipped)
    for (const glm::dvec2& c : light)
      if (!(glm::dot(measure.normal, glm::dvec3(c, 0.0) - measure.receiver) > 0.0)) return;  // below the horizon
  // The border's terms, a walk's set-up: Lambert's all at once (the
  // light's sides subtend wide angles, where each was a call to atan2).
  std::array<double, kMaxCorners + kLambertLanes> sides{};
  if (measure.integral == Integral::Weighted) {
    LambertTerms t = terms();
    for (size_t k = 0; k < n; ++k) add_term(light[k], light[(k + 1) % n], 1.0, t);
    t.each(sides.data());
  } else {
    for (size_t k = 0; k < n; ++k) sides[k] = 0.5 * cross2(light[k], light[(k + 1) % n]);  // the shoelace's
  }
  for (size_t k = 0; k < n; ++k) {
    border_[k + 1] = border_[k] + sides[k];
    side_[k] = light[(k + 1) % n] - light[k];
    offset_[k] = cross2(side_[k], light[k]);
  }
  usable_ = true;
}

void ChainIntegral::add_term(const glm::dvec2& u, const glm::dvec2& v, double sign, LambertTerms& sum) const {
  if (measure_.integral == Integral::Area) sum.total += sign * (0.5 * cross2(u, v));
  else sum.push(u.x, u.y, v.x, v.y, 0.5 * sign);  // Lambert: half its angle times the cosine
}

void ChainIntegral::add_g(const glm::dvec2& x, int k, double sign, LambertTerms& sum) const {
  const glm::dvec2 c = light_[size_t(k)], e = light_[(size_t(k) + 1) % light_.size()] - c;
  const double den = cross2(x, e);
  const glm::dvec2 border = std::abs(den) > 1e-300 ? x * (cross2(c, e) / den) : c;  // B_x
  add_term(x, border, sign, sum);
  sum.total -= sign * border_[size_t(k)];
  add_term(c, border, -sign, sum);
}

void ChainIntegral::edge(const glm::dvec2& a, const glm::dvec2& b, std::uint32_t out_a, std::uint32_t out_b,
                         bool a_end, bool b_end, LambertTerms& sum) const {
  // An edge with both ends beyond one side misses the convex light and adds
  // nothing (the walk skips most such edges before lifting them,
  // core/light_wedges.h, and most of the rest before calling).
  const size_t n = light_.size();
  if ((out_a & out_b) != 0u) return;
  const bool ia = out_a == 0u, ib = out_b == 0u;
  glm::dvec2 u = a, v = b;
  if (!ia || !ib) {
    // The part of the edge inside the light (Cyrus-Beck); an end point
    // inside stays itself, so that its neighbour's G still cancels.
    const glm::dvec2 d = b - a;
    double t0 = 0.0, t1 = 1.0;
    for (size_t k = 0; k < n; ++k) {
      const glm::dvec2 e = side_[k];
      const double fa = cross2(e, a) - offset_[k], fd = cross2(e, d);
      if (fd == 0.0) {
        if (fa < 0.0 && !ia && !ib) return;  // parallel, outside
        continue;
      }
      const double t = -fa / fd;
      if (fd > 0.0) t0 = std::max(t0, t);
      else t1 = std::min(t1, t);
    }
    if (!ia && !ib) {
      if (!(t0 < t1)) return;  // misses the light
      u = a + t0 * d;
      v = a + t1 * d;
    } else if (ia) {
      v = a + std::clamp(t1, 0.0, 1.0) * d;
    } else {
      u = a + std::clamp(t0, 0.0, 1.0) * d;
    }
  }
  const int ku = sector(u), kv = sector(v);
  add_term(u, v, 1.0, sum);
  if (ku != kv) {
    // The wedge's border crosses corner 0's ray when it runs from a later
    // sector to an earlier one; for an edge in line with the centre the
    // sign of the sweep is rounding, and the sectors' order decides.
    const int corners = int(n);
    const double sweep = cross2(u, v);
    const bool ccw = std::abs(sweep) > 1e-12 * glm::length(u) * glm::length(v) ? sweep > 0.0
                                                                              : (kv - ku + corners) % corners == 1;
    if (ccw && kv < ku) sum.total -= border_[n];
    if (!ccw && kv > ku) sum.total += border_[n];
  }
  if (!ib || b_end) add_g(v, kv, 1.0, sum);
  if (!ia || a_end) add_g(u, ku, -1.0, sum);
}

RoundChain::RoundChain(const glm::dvec2& axes, const LightPlaneMeasure& measure)
    : axes_(axes), box_(axes * (1.0 + 1e-9)), measure_(measure) {
  if (measure.integral != Integral::Weighted || !(axes.x > 0.0 && axes.y > 0.0)) return;
  if (measure.facet != glm::dvec3(0.0)) return;  // a facet plane clips the light
  // The ellipse's lowest point against the receiver's tangent plane.
  const double low = -std::hypot(measure.normal.x * axes.x, measure.normal.y * axes.y);
  usable_ = low - glm::dot(measure.normal, measure.receiver) > 1e-9 * (1.0 + glm::length(measure.receiver));
}

void RoundChain::add_term(const glm::dvec2& u, const glm::dvec2& v, double sign, LambertTerms& sum) const {
  const glm::dvec2 a = u * axes_, b = v * axes_;  // the unit disk's points on the ellipse
  sum.push(a.x, a.y, b.x, b.y, 0.5 * sign);    // Lambert: half its angle times the cosine
}

void RoundChain::add_ray(const glm::dvec2& x, double sign, LambertTerms& sum) const {
  const double l = glm::length(x);
  if (!(l < 1e-12)) add_term(x, x / l, sign, sum);
}

void RoundChain::edge(const glm::dvec2& a, const glm::dvec2& b, bool a_end, bool b_end, LambertTerms& sum) const {
  // Most edges that reach the chain miss the light; those with both ends
  // beyond one side of its bounding box (by a relative margin of 1e-9) add
  // nothing, found without the divisions and the quadratic below (whose
  // rounding, for the far lifts of long edges, is all it could add).
  if ((a.x > box_.x && b.x > box_.x) || (a.x < -box_.x && b.x < -box_.x) || (a.y > box_.y && b.y > box_.y) ||
      (a.y < -box_.y && b.y < -box_.y))
    return;
  // As round_edge_contribution: the part of the edge inside the unit disk.
  const glm::dvec2 A = a / axes_, B = b / axes_, d = B - A;
  const double qa = glm::dot(d, d), qb = 2.0 * glm::dot(A, d), qc = glm::dot(A, A) - 1.0;
  const double disc = qb * qb - 4.0 * qa * qc;
  if (!(qa > 1e-30) || !(disc > 0.0)) return;  // outside: both ends are too, no rays to keep
  const double r = std::sqrt(disc);
  const double s0 = std::max(0.0, (-qb - r) / (2.0 * qa)), s1 = std::min(1.0, (-qb + r) / (2.0 * qa));
  if (!(s1 > s0)) return;
  const bool a_in = s0 == 0.0, b_in = s1 == 1.0;  // an end inside the disk, whose ray a neighbour shares
  const glm::dvec2 p = a_in ? A : A + s0 * d, q = b_in ? B : A + s1 * d;
  const double lp = glm::length(p), lq = glm::length(q);
  // In line with the centre: |A x (A + d)| < 1e-12 |A| |A + d|, whose square
  // roots are needed only where the squares do not already decide it (their
  // rounding is far below the 1% margin).
  const double cr = std::abs(cross2(A, A + d));
  const bool in_line = !(cr * cr > 1.01e-24 * glm::dot(A, A) * glm::dot(A + d, A + d)) &&
                       cr < 1e-12 * glm::length(A) * glm::length(A + d);
  const bool dropped = in_line || lp < 1e-12 || lq < 1e-12;
  if (dropped) {
    // round_edge_contribution adds 0: give back the rays its neighbours
    // left out for it.
    if (a_in && !a_end) add_ray(p, 1.0, sum);
    if (b_in && !b_end) add_ray(q, -1.0, sum);
    return;
  }
  add_term(p, q, 1.0, sum);
  if (b_in && b_end) add_ray(q, 1.0, sum);
  if (a_in && a_end) add_ray(p, -1.0, sum);
  // The arc from q's rim point back to p's in k equal steps.
  const glm::dvec2 rq = q / lq, rp = p / lp;
  constexpr double kStep = 2.0 * M_PI / kMaxRoundSegments;
  int k = 1;
  double sweep = 0.0;
  if (glm::dot(p, q) < std::cos(kStep) * lp * lq) {  // more than one step: as round_edge_contribution
    sweep = std::atan2(cross2(p, q), glm::dot(p, q));
    k = std::clamp(int(std::ceil(std::abs(sweep) / kStep)), 1, kMaxSliverArc);
  }
  if (k == 1) {
    add_term(rq, rp, 1.0, sum);
    return;
  }
  const double tq = std::atan2(rq.y, rq.x);
  glm::dvec2 prev = rq;
  for (int i = 1; i <= k; ++i) {
    const double t = tq - sweep * double(i) / double(k);
    const glm::dvec2 cur = i == k ? rp : glm::dvec2(std::cos(t), std::sin(t));
    add_term(prev, cur, 1.0, sum);
    prev = cur;
  }
}

}  // namespace assm
