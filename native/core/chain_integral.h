#pragma once
// Section 4.2's radial integration summed along contours: the same sum as
// edge_contribution over every edge of the kernel, at a fraction of the cost
// (the CPU backend's per-edge work).
//
// Both measures are sums of one term per polygon edge, term(u -> v): the
// shoelace cross(u, v) / 2 for the area, Lambert's angle times the cosine
// of its plane for the irradiance. For an edge u -> v inside the light,
// W \ T is bounded by the ray from u out to the border (B_u), the border
// from B_u to B_v, the ray back to v and the edge reversed, so
//     measure(T) - measure(W) = term(u -> v) + G(v) - G(u),
//     G(x) = term(x -> B_x) - F(x),
// with F(x) the border's terms from the light's corner 0 round to B_x
// (plus the whole border where the edge's wedge crosses corner 0's ray).
// A contour vertex inside the kernel ends one edge and starts the next at
// the same point (the vertex lies on a block side, and both blocks lift it
// with the side's occluder sample), so its G cancels: only the vertices on
// the kernel's border, and the points where an edge crosses the light's
// border, need G. An edge clipped to the light is split there (the measure
// of W \ T is additive along the edge; outside the light it is zero).
//
// The fast path needs the whole light above the receiver's horizon (the
// Lambert terms of the light alone then are the clipped polygon's): a light
// crossing it is clipped to it first (contour_visibility), and where even
// that cannot be (the horizon through the light's centre), and for round
// lights, callers use edge_contribution.
#include "core/lambert_sum.h"
#include "core/radial_integration.h"

#include <array>
#include <cstdint>
#include <span>

namespace assm {

class ChainIntegral {
 public:
  // `clipped`: the light is already clipped to the receiver's horizon
  // (its corners on the horizon may lie a rounding below it).
  ChainIntegral(std::span<const glm::dvec2> light, const LightPlaneMeasure& measure, bool clipped = false);
  // False where the light crosses the receiver's horizon (or has too many
  // corners): use edge_contribution then, or clip it first.
  bool usable() const { return usable_; }
  // Edge a -> b's share of the kernel's sum; a_end / b_end: the end point
  // is a chain end (on the kernel's border), whose G no other edge cancels.
  double edge(const glm::dvec2& a, const glm::dvec2& b, bool a_end, bool b_end) const {
    return edge(a, b, outside(a), outside(b), a_end, b_end);
  }
  // The same with the ends' outside() bits, which a walk computes once per
  // contour vertex (two edges share each) and tests before calling: where
  // out_a & out_b is not 0 the edge adds nothing.
  double edge(const glm::dvec2& a, const glm::dvec2& b, std::uint32_t out_a, std::uint32_t out_b, bool a_end,
              bool b_end) const {
    LambertTerms sum = terms();
    edge(a, b, out_a, out_b, a_end, b_end, sum);
    return sum.sum();
  }
  // The same added to `sum` (from terms()), whose Lambert terms are summed
  // a vector at a time: a walk gathers all its edges' terms there.
  void edge(const glm::dvec2& a, const glm::dvec2& b, std::uint32_t out_a, std::uint32_t out_b, bool a_end,
            bool b_end, LambertTerms& sum) const;
  LambertTerms terms() const { return {measure_.receiver, measure_.normal}; }
  // Which of the light's sides x is beyond: bit k set where x is outside
  // side k's half-plane (the light is convex: an edge with both ends beyond
  // one side misses it).
  std::uint32_t outside(const glm::dvec2& x) const {
    std::uint32_t out = 0u;
    for (size_t k = 0; k < light_.size(); ++k)
      out |= std::uint32_t(side_[k].x * x.y - side_[k].y * x.x < offset_[k]) << k;
    return out;
  }
  // The whole light's measure (its border's terms), where usable().
  double light_measure() const { return border_[light_.size()]; }

 private:
  static constexpr size_t kMaxCorners = kMaxClipVertices;
  int sector(const glm::dvec2& x) const {  // the border edge the ray through x meets
    const size_t n = light_.size();
    for (size_t k = 0; k < n; ++k) {
      const glm::dvec2 a = light_[k], b = light_[k + 1 < n ? k + 1 : 0];
      if (a.x * x.y - a.y * x.x >= 0.0 && b.x * x.y - b.y * x.x < 0.0) return int(k);
    }
    return 0;  // x at the centre: any sector (its terms vanish)
  }
  void add_term(const glm::dvec2& u, const glm::dvec2& v, double sign, LambertTerms& sum) const;  // sign term(u -> v)
  void add_g(const glm::dvec2& x, int k, double sign, LambertTerms& sum) const;            // sign G(x)

  std::span<const glm::dvec2> light_;
  LightPlaneMeasure measure_;
  std::array<double, kMaxCorners + 1> border_{};  // F at corner k: the border's terms from corner 0
  // Side k from corner k to k + 1, and cross2(side, corner): x is on the
  // inner side of it where cross2(side, x) >= offset (the per-edge tests).
  std::array<glm::dvec2, kMaxCorners> side_{};
  std::array<double, kMaxCorners> offset_{};
  bool usable_ = false;
};

// A polygon light clipped by m's facet plane (LightPlaneMeasure::facet) and
// by the receiver's horizon, where either cuts it (the irradiance measure
// counts only the part above both), is the convex polygon of its part
// above them, whose measure with neither plane is the clipped measure.
// Where it still holds the light's centre more than `margin` inside, the
// radial integration and its chain sums apply to it as to any light
// (section 4.2): true, and the polygon in `out`, for a ChainIntegral with
// `clipped` set and no facet. A receiver whose horizon crosses the light
// (walls, and most receivers beside a wide light) then sums its edges along
// chains too, not each edge's clipped wedge on its own.
bool clip_to_measure(std::span<const glm::dvec2> light, const LightPlaneMeasure& m, double margin, ClipPolygon& out);

// The same for round lights (the ellipse x^2/a^2 + y^2/b^2 <= 1, a = b for
// disks): round_edge_contribution measures, per edge, the sliver between
// the part p -> q of the edge inside the ellipse and the rim's arc at the
// same angles: term(p -> q), the ray out from q, the arc back and the ray
// in to p. A contour vertex inside the ellipse is one edge's q and the
// next one's p, so its rays cancel, and only the chain ends (and edges
// round_edge_contribution drops) keep theirs. The arc is subdivided as
// round_edge_contribution does, so the sum is the same to rounding. Usable
// with the irradiance measure where the whole ellipse is above the
// receiver's horizon (no clipping).
class RoundChain {
 public:
  RoundChain(const glm::dvec2& axes, const LightPlaneMeasure& measure);
  bool usable() const { return usable_; }
  double edge(const glm::dvec2& a, const glm::dvec2& b, bool a_end, bool b_end) const {
    LambertTerms sum = terms();
    edge(a, b, a_end, b_end, sum);
    return sum.sum();
  }
  // As ChainIntegral's, into `sum`.
  void edge(const glm::dvec2& a, const glm::dvec2& b, bool a_end, bool b_end, LambertTerms& sum) const;
  LambertTerms terms() const { return {measure_.receiver, measure_.normal}; }
  // Which sides of the ellipse's bounding box (with its margin) x is
  // beyond: where outside(a) & outside(b) is not 0, edge() adds nothing.
  std::uint32_t outside(const glm::dvec2& x) const {
    return std::uint32_t(x.x > box_.x) | std::uint32_t(x.x < -box_.x) << 1 | std::uint32_t(x.y > box_.y) << 2 |
           std::uint32_t(x.y < -box_.y) << 3;
  }

 private:
  // sign term(u -> v), u and v in unit-disk coordinates; sign term(x -> its rim point).
  void add_term(const glm::dvec2& u, const glm::dvec2& v, double sign, LambertTerms& sum) const;
  void add_ray(const glm::dvec2& x, double sign, LambertTerms& sum) const;

  glm::dvec2 axes_;
  glm::dvec2 box_;  // the ellipse's bounding box with a relative margin: edges wholly beyond one side miss it
  LightPlaneMeasure measure_;
  bool usable_ = false;
};

}  // namespace assm
