// Highway's per-target compilation: this file includes itself once per
// SIMD target through foreach_target.h (see lambert_sum.h).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "core/lambert_sum.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>
#include <hwy/contrib/math/math-inl.h>

#include "core/lambert_sum.h"

#include <glm/geometric.hpp>

#include <limits>
#include <numbers>

HWY_BEFORE_NAMESPACE();
namespace assm::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// sum + atan2(s, c) / s * w, lane by lane, for s > 0: atan on [0, 1] (well
// conditioned at every angle) of the smaller of s and |c| over the larger,
// then the octant.
template <class D, class V = hn::Vec<D>>
V AddEdgeTerms(D d, V vs, V vc, V vw, V sum) {
  const auto half_pi = hn::Set(d, std::numbers::pi / 2.0), pi = hn::Set(d, std::numbers::pi);
  const auto ac = hn::Abs(vc);
  const auto steep = hn::Gt(vs, ac);
  const auto t = hn::Div(hn::Min(vs, ac), hn::Max(vs, ac));
  auto angle = hn::Atan(d, t);
  angle = hn::IfThenElse(steep, hn::Sub(half_pi, angle), angle);
  angle = hn::IfThenElse(hn::Lt(vc, hn::Zero(d)), hn::Sub(pi, angle), angle);
  return hn::MulAdd(hn::Div(angle, vs), vw, sum);
}

double LambertSum(const double* s, const double* c, const double* w, int n) {
  const hn::CappedTag<double, kLambertLanes> d;
  const int lanes = int(hn::Lanes(d));
  auto sum = hn::Zero(d);
  for (int k = 0; k < n; k += lanes)
    sum = AddEdgeTerms(d, hn::Load(d, s + k), hn::Load(d, c + k), hn::Load(d, w + k), sum);
  return hn::GetLane(hn::SumOfLanes(d, sum));
}

// glm's cross, dot and length in its order of operations, without fused
// multiply-adds (this file is built with -ffp-contract=off): the bits of
// LambertEdges::push.
template <class D, class V = hn::Vec<D>>
V Dot3(V ax, V ay, V az, V bx, V by, V bz) {
  return hn::Add(hn::Add(hn::Mul(ax, bx), hn::Mul(ay, by)), hn::Mul(az, bz));
}

bool LambertPolygonSum(const double* v, int n, const double* normal, double* out) {
  const hn::CappedTag<double, kLambertLanes> d;
  using V = hn::Vec<decltype(d)>;
  const int lanes = int(hn::Lanes(d));
  const auto nx = hn::Set(d, normal[0]), ny = hn::Set(d, normal[1]), nz = hn::Set(d, normal[2]);
  const auto tiny = hn::Set(d, 1e-300), one = hn::Set(d, 1.0), zero = hn::Zero(d);
  auto sum = hn::Zero(d);
  for (int k = 0; k < n; k += lanes) {
    V ax, ay, az, bx, by, bz;
    hn::LoadInterleaved3(d, v + 3 * k, ax, ay, az);
    hn::LoadInterleaved3(d, v + 3 * (k + 1), bx, by, bz);
    const auto cx = hn::Sub(hn::Mul(ay, bz), hn::Mul(by, az));
    const auto cy = hn::Sub(hn::Mul(az, bx), hn::Mul(bz, ax));
    const auto cz = hn::Sub(hn::Mul(ax, by), hn::Mul(bx, ay));
    const auto len = hn::Sqrt(Dot3<decltype(d)>(cx, cy, cz, cx, cy, cz));
    // The tail's lanes are lambert_sum's neutral edges (angle pi / 4, weight 0).
    const auto edge = hn::FirstN(d, size_t(n - k));
    if (!hn::AllTrue(d, hn::Or(hn::Not(edge), hn::Gt(len, tiny)))) return false;
    const auto vs = hn::IfThenElse(edge, len, one);
    const auto vc = hn::IfThenElse(edge, Dot3<decltype(d)>(ax, ay, az, bx, by, bz), one);
    const auto vw = hn::IfThenElse(edge, Dot3<decltype(d)>(nx, ny, nz, cx, cy, cz), zero);
    sum = AddEdgeTerms(d, vs, vc, vw, sum);
  }
  *out = hn::GetLane(hn::SumOfLanes(d, sum));
  return true;
}

// LambertTerms' sum, or with `each` each term on its own (stored there, a
// whole vector at a time): lanes past n are neutral (weight 0).
double LambertTermSum(const LambertTerms* t, double* each) {
  const hn::CappedTag<double, kLambertLanes> d;
  const int lanes = int(hn::Lanes(d));
  const auto rx = hn::Set(d, t->receiver.x), ry = hn::Set(d, t->receiver.y), az = hn::Set(d, -t->receiver.z);
  const auto nx = hn::Set(d, t->normal.x), ny = hn::Set(d, t->normal.y), nz = hn::Set(d, t->normal.z);
  const auto one = hn::Set(d, 1.0), zero = hn::Zero(d);
  auto sum = hn::Zero(d);
  for (int k = 0; k < t->n; k += lanes) {
    const auto ax = hn::Sub(hn::Load(d, t->ux.data() + k), rx), ay = hn::Sub(hn::Load(d, t->uy.data() + k), ry);
    const auto bx = hn::Sub(hn::Load(d, t->vx.data() + k), rx), by = hn::Sub(hn::Load(d, t->vy.data() + k), ry);
    // a x b with a.z = b.z = az, as glm::cross.
    const auto cx = hn::Sub(hn::Mul(ay, az), hn::Mul(by, az));
    const auto cy = hn::Sub(hn::Mul(az, bx), hn::Mul(az, ax));
    const auto cz = hn::Sub(hn::Mul(ax, by), hn::Mul(bx, ay));
    const auto len2 = Dot3<decltype(d)>(cx, cy, cz, cx, cy, cz);
    const auto live = hn::And(hn::Gt(len2, zero), hn::FirstN(d, size_t(t->n - k)));
    const auto vs = hn::IfThenElse(live, hn::Sqrt(len2), one);
    const auto vc = hn::IfThenElse(live, Dot3<decltype(d)>(ax, ay, az, bx, by, az), one);
    const auto w = hn::Mul(hn::Load(d, t->weight.data() + k), Dot3<decltype(d)>(nx, ny, nz, cx, cy, cz));
    if (each) hn::StoreU(AddEdgeTerms(d, vs, vc, hn::IfThenElse(live, w, zero), zero), d, each + k);
    else sum = AddEdgeTerms(d, vs, vc, hn::IfThenElse(live, w, zero), sum);
  }
  return hn::GetLane(hn::SumOfLanes(d, sum));
}

// lambert_polygon_sums: lanes are receivers, the loop runs over the
// polygon's corners; lanes past the receivers repeat the last one.
void LambertPolygonSums(const double* centre, const double* a, const double* b, int m, ReceiverLanes* r) {
  const hn::CappedTag<double, 8> d;
  using V = hn::Vec<decltype(d)>;
  const int lanes = int(hn::Lanes(d));
  const auto tiny = hn::Set(d, 1e-300), one = hn::Set(d, 1.0), zero = hn::Zero(d);
  const auto nan = hn::Set(d, std::numeric_limits<double>::quiet_NaN());
  for (int i = r->n; i % lanes != 0; ++i) {
    r->px[size_t(i)] = r->px[size_t(i - 1)], r->py[size_t(i)] = r->py[size_t(i - 1)];
    r->pz[size_t(i)] = r->pz[size_t(i - 1)], r->nx[size_t(i)] = r->nx[size_t(i - 1)];
    r->ny[size_t(i)] = r->ny[size_t(i - 1)], r->nz[size_t(i)] = r->nz[size_t(i - 1)];
  }
  for (int i = 0; i < r->n; i += lanes) {
    const auto nx = hn::Load(d, r->nx.data() + i), ny = hn::Load(d, r->ny.data() + i),
               nz = hn::Load(d, r->nz.data() + i);
    const auto dx = hn::Sub(hn::Set(d, centre[0]), hn::Load(d, r->px.data() + i));
    const auto dy = hn::Sub(hn::Set(d, centre[1]), hn::Load(d, r->py.data() + i));
    const auto dz = hn::Sub(hn::Set(d, centre[2]), hn::Load(d, r->pz.data() + i));
    const auto corner = [&](int k, V& x, V& y, V& z) {
      x = hn::Add(hn::Add(dx, hn::Set(d, a[3 * k])), hn::Set(d, b[3 * k]));
      y = hn::Add(hn::Add(dy, hn::Set(d, a[3 * k + 1])), hn::Set(d, b[3 * k + 1]));
      z = hn::Add(hn::Add(dz, hn::Set(d, a[3 * k + 2])), hn::Set(d, b[3 * k + 2]));
    };
    V fx, fy, fz;
    corner(0, fx, fy, fz);
    auto above = hn::Ge(Dot3<decltype(d)>(nx, ny, nz, fx, fy, fz), zero);
    V ax = fx, ay = fy, az = fz;
    auto sum = zero;
    for (int k = 1; k <= m; ++k) {
      V bx = fx, by = fy, bz = fz;
      if (k < m) {
        corner(k, bx, by, bz);
        above = hn::And(above, hn::Ge(Dot3<decltype(d)>(nx, ny, nz, bx, by, bz), zero));
      }
      // As LambertPolygonSum's edge, lane by lane.
      const auto cx = hn::Sub(hn::Mul(ay, bz), hn::Mul(by, az));
      const auto cy = hn::Sub(hn::Mul(az, bx), hn::Mul(bz, ax));
      const auto cz = hn::Sub(hn::Mul(ax, by), hn::Mul(bx, ay));
      const auto len = hn::Sqrt(Dot3<decltype(d)>(cx, cy, cz, cx, cy, cz));
      const auto live = hn::Gt(len, tiny);
      const auto vs = hn::IfThenElse(live, len, one);
      const auto vc = hn::IfThenElse(live, Dot3<decltype(d)>(ax, ay, az, bx, by, bz), one);
      const auto vw = hn::IfThenElse(live, Dot3<decltype(d)>(nx, ny, nz, cx, cy, cz), zero);
      sum = AddEdgeTerms(d, vs, vc, vw, sum);
      ax = bx, ay = by, az = bz;
    }
    hn::Store(hn::IfThenElse(above, sum, nan), d, r->sum.data() + i);
  }
}

bool AllAbove(const double* v, int n, const double* normal) {
  const hn::CappedTag<double, kLambertLanes> d;
  using V = hn::Vec<decltype(d)>;
  const int lanes = int(hn::Lanes(d));
  const auto nx = hn::Set(d, normal[0]), ny = hn::Set(d, normal[1]), nz = hn::Set(d, normal[2]);
  auto below = hn::FirstN(d, 0);  // no lane
  for (int k = 0; k < n; k += lanes) {
    V x, y, z;
    hn::LoadInterleaved3(d, v + 3 * k, x, y, z);
    // !(dot >= 0): NaN counts as below, as in the scalar test.
    const auto ok = hn::Ge(Dot3<decltype(d)>(nx, ny, nz, x, y, z), hn::Zero(d));
    below = hn::Or(below, hn::AndNot(ok, hn::FirstN(d, size_t(n - k))));
  }
  return hn::AllFalse(d, below);
}

}  // namespace assm::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace assm {
HWY_EXPORT(LambertSum);
HWY_EXPORT(LambertPolygonSum);
HWY_EXPORT(AllAbove);
HWY_EXPORT(LambertTermSum);
HWY_EXPORT(LambertPolygonSums);

namespace {
void pad(LambertTerms& t) {  // a whole last vector, its lanes neutral
  for (int m = t.n; m % kLambertLanes != 0; ++m)
    t.ux[size_t(m)] = t.uy[size_t(m)] = t.vx[size_t(m)] = t.vy[size_t(m)] = t.weight[size_t(m)] = 0.0;
}
}  // namespace

void LambertTerms::flush() {
  if (n == 0) return;
  pad(*this);
  total += HWY_DYNAMIC_DISPATCH(LambertTermSum)(this, nullptr);
  n = 0;
}

void LambertTerms::each(double* out) {
  pad(*this);
  HWY_DYNAMIC_DISPATCH(LambertTermSum)(this, out);
}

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

static_assert(sizeof(glm::dvec3) == 3 * sizeof(double));  // read as interleaved doubles

bool lambert_polygon_sum(const glm::dvec3* v, int n, const glm::dvec3& normal, double& sum) {
  return HWY_DYNAMIC_DISPATCH(LambertPolygonSum)(&v[0].x, n, &normal.x, &sum);
}

void lambert_polygon_sums(const glm::dvec3& centre, const glm::dvec3* a, const glm::dvec3* b, int m,
                          ReceiverLanes& receivers) {
  if (receivers.n == 0) return;
  HWY_DYNAMIC_DISPATCH(LambertPolygonSums)(&centre.x, &a[0].x, &b[0].x, m, &receivers);
}

bool all_above(const glm::dvec3* v, int n, const glm::dvec3& normal) {
  return HWY_DYNAMIC_DISPATCH(AllAbove)(&v[0].x, n, &normal.x);
}

}  // namespace assm
#endif
