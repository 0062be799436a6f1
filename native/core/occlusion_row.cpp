// Highway's per-target compilation: this file includes itself once per
// SIMD target through foreach_target.h (see occlusion_row.h).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "core/occlusion_row.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include "core/occlusion_row.h"

#include <algorithm>
#include <cstring>

HWY_BEFORE_NAMESPACE();
namespace assm::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Each plane's signed distance v (positive: above) and the rounding bound
// within which float may have decided its sign.
template <class D, class V>
void PlaneTerms(D d, const RowPlane& p, V x, V s, V zk, V& v, V& bound) {
  const auto u = hn::Mul(hn::Add(hn::Mul(hn::Set(d, p.kx), x), hn::Set(d, p.a)), s);
  const auto w = hn::Mul(hn::Set(d, p.nz), zk), plane = hn::Set(d, p.plane);
  v = hn::Sub(hn::Sub(u, w), plane);
  bound = hn::Mul(hn::Set(d, 1e-4f), hn::Add(hn::Add(hn::Abs(u), hn::Abs(w)), hn::Abs(plane)));
}

template <bool kFacet>
RowBits RowTestPlanes(const RowTerms& t, const float* z) {
  const hn::ScalableTag<float> d;
  const size_t n = hn::Lanes(d);
  const auto texel = hn::Set(d, t.texel), x_lo = hn::Set(d, t.x_lo), z_limit = hn::Set(d, t.z_limit);
  const auto ortho = hn::Set(d, t.ortho ? 1.0f : 0.0f), persp = hn::Set(d, t.ortho ? 0.0f : 1.0f);
  const auto zero = hn::Zero(d);
  RowBits out;
  const size_t count = size_t(std::clamp(t.count, 0, kRowSamples));
  for (size_t k = 0; k < count; k += n) {
    const auto zk = hn::LoadU(d, z + k);
    const auto x = hn::Add(x_lo, hn::Mul(hn::Iota(d, float(k)), texel));
    const auto s = hn::Add(ortho, hn::Mul(persp, zk));
    auto v = zero, bound = zero;
    PlaneTerms(d, t.tangent, x, s, zk, v, bound);
    auto above = hn::Gt(v, zero), near = hn::Le(hn::Abs(v), bound);
    if constexpr (kFacet) {
      PlaneTerms(d, t.facet, x, s, zk, v, bound);
      above = hn::And(above, hn::Gt(v, zero));
      near = hn::Or(near, hn::Le(hn::Abs(v), bound));
    }
    const auto closer = hn::Lt(zk, z_limit);
    // StoreMaskBits writes ceil(n / 8) bytes, lane i as bit i.
    std::uint8_t occ[8] = {}, unsure[8] = {};
    hn::StoreMaskBits(d, hn::And(closer, above), occ);
    hn::StoreMaskBits(d, hn::And(closer, near), unsure);
    std::uint64_t o = 0, u8 = 0;
    std::memcpy(&o, occ, sizeof(o));
    std::memcpy(&u8, unsure, sizeof(u8));
    out.occluding |= o << k;
    out.unsure |= u8 << k;
  }
  return out;
}

RowBits RowTest(const RowTerms& t, const float* z) {
  return t.has_facet ? RowTestPlanes<true>(t, z) : RowTestPlanes<false>(t, z);
}

const char* TargetName() { return hwy::TargetName(HWY_TARGET); }

}  // namespace assm::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace assm {
HWY_EXPORT(RowTest);
HWY_EXPORT(TargetName);

RowBits row_test(const RowTerms& terms, const float* z) { return HWY_DYNAMIC_DISPATCH(RowTest)(terms, z); }

const char* row_test_target() { return HWY_DYNAMIC_DISPATCH(TargetName)(); }

}  // namespace assm
#endif
