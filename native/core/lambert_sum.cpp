// Highway's per-target compilation: this file includes itself once per
// SIMD target through foreach_target.h (see lambert_sum.h).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "core/lambert_sum.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>
#include <hwy/contrib/math/math-inl.h>

#include "core/lambert_sum.h"

#include <glm/geometric.hpp>

#include <numbers>

HWY_BEFORE_NAMESPACE();
namespace assm::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

double LambertSum(const double* s, const double* c, const double* w, int n) {
  const hn::CappedTag<double, kLambertLanes> d;
  const int lanes = int(hn::Lanes(d));
  const auto half_pi = hn::Set(d, std::numbers::pi / 2.0), pi = hn::Set(d, std::numbers::pi);
  auto sum = hn::Zero(d);
  for (int k = 0; k < n; k += lanes) {
    const auto vs = hn::Load(d, s + k), vc = hn::Load(d, c + k), vw = hn::Load(d, w + k);
    // atan2(s, c) for s > 0 from atan on [0, 1] (well conditioned at every
    // angle): the smaller of s and |c| over the larger, then the octant.
    const auto ac = hn::Abs(vc);
    const auto steep = hn::Gt(vs, ac);
    const auto t = hn::Div(hn::Min(vs, ac), hn::Max(vs, ac));
    auto angle = hn::Atan(d, t);
    angle = hn::IfThenElse(steep, hn::Sub(half_pi, angle), angle);
    angle = hn::IfThenElse(hn::Lt(vc, hn::Zero(d)), hn::Sub(pi, angle), angle);
    sum = hn::MulAdd(hn::Div(angle, vs), vw, sum);
  }
  return hn::GetLane(hn::SumOfLanes(d, sum));
}

}  // namespace assm::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace assm {
HWY_EXPORT(LambertSum);

void LambertEdges::push(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& normal) {
  const glm::dvec3 x = glm::cross(a, b);
  const double len = glm::length(x);
  if (!(len > 1e-300)) return;
  s[size_t(n)] = len;
  c[size_t(n)] = glm::dot(a, b);
  w[size_t(n)] = glm::dot(normal, x);
  ++n;
}

double lambert_sum(LambertEdges& e) {
  // Whole vectors: neutral edges (angle pi / 4, weight 0) pad the last one.
  int m = e.n;
  for (; m % kLambertLanes != 0; ++m) {
    e.s[size_t(m)] = 1.0;
    e.c[size_t(m)] = 1.0;
    e.w[size_t(m)] = 0.0;
  }
  return HWY_DYNAMIC_DISPATCH(LambertSum)(e.s.data(), e.c.data(), e.w.data(), m);
}

}  // namespace assm
#endif
