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
// Lambert terms of the light alone then are the clipped polygon's); where
// it is not, and for round lights, callers use edge_contribution.
#include "core/radial_integration.h"

#include <array>
#include <span>

namespace assm {

class ChainIntegral {
 public:
  ChainIntegral(std::span<const glm::dvec2> light, const LightPlaneMeasure& measure);
  // False where the light crosses the receiver's horizon (or has too many
  // corners): use edge_contribution then.
  bool usable() const { return usable_; }
  // Edge a -> b's share of the kernel's sum; a_end / b_end: the end point
  // is a chain end (on the kernel's border), whose G no other edge cancels.
  double edge(const glm::dvec2& a, const glm::dvec2& b, bool a_end, bool b_end) const;
  // term(u -> v) of the measure.
  double term(const glm::dvec2& u, const glm::dvec2& v) const;
  // The whole light's measure (its border's terms), where usable().
  double light_measure() const { return border_[light_.size()]; }

 private:
  static constexpr size_t kMaxCorners = kMaxClipVertices;
  bool inside(const glm::dvec2& x) const;
  int sector(const glm::dvec2& x) const;  // the border edge the ray through x meets
  double g(const glm::dvec2& x, int k) const;

  std::span<const glm::dvec2> light_;
  LightPlaneMeasure measure_;
  std::array<double, kMaxCorners + 1> border_{};  // F at corner k: the border's terms from corner 0
  bool usable_ = false;
};

}  // namespace assm
