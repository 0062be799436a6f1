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
void PlaneTerms(D d, V kx, V a, V nz, V plane, V x, V s, V zk, V& v, V& bound) {
  const auto u = hn::Mul(hn::Add(hn::Mul(kx, x), a), s);
  const auto w = hn::Mul(nz, zk);
  v = hn::Sub(hn::Sub(u, w), plane);
  bound = hn::Mul(hn::Set(d, 1e-4f), hn::Add(hn::Add(hn::Abs(u), hn::Abs(w)), hn::Abs(plane)));
}

// Rows r < rows of depths z + r stride, row r's planes' a in a_tangent[r]
// and a_facet[r]: the terms common to the rows are broadcast once.
template <bool kFacet>
void RowTestPlanes(const RowTerms& t, const float* a_tangent, const float* a_facet, const float* z, size_t stride,
                   int rows, RowBits* out) {
  const hn::ScalableTag<float> d;
  const size_t n = hn::Lanes(d);
  const auto texel = hn::Set(d, t.texel), x_lo = hn::Set(d, t.x_lo), z_limit = hn::Set(d, t.z_limit);
  const auto ortho = hn::Set(d, t.ortho ? 1.0f : 0.0f), persp = hn::Set(d, t.ortho ? 0.0f : 1.0f);
  const auto zero = hn::Zero(d);
  const auto kx = hn::Set(d, t.tangent.kx), nz = hn::Set(d, t.tangent.nz), plane = hn::Set(d, t.tangent.plane);
  const auto fkx = hn::Set(d, t.facet.kx), fnz = hn::Set(d, t.facet.nz), fplane = hn::Set(d, t.facet.plane);
  const size_t count = size_t(std::clamp(t.count, 0, kRowSamples));
  for (int r = 0; r < rows; ++r) {
    const float* zr = z + size_t(r) * stride;
    const auto a = hn::Set(d, a_tangent[r]), fa = kFacet ? hn::Set(d, a_facet[r]) : zero;
    RowBits bits;
    for (size_t k = 0; k < count; k += n) {
      const auto zk = hn::LoadU(d, zr + k);
      const auto x = hn::Add(x_lo, hn::Mul(hn::Iota(d, float(k)), texel));
      const auto s = hn::Add(ortho, hn::Mul(persp, zk));
      auto v = zero, bound = zero;
      PlaneTerms(d, kx, a, nz, plane, x, s, zk, v, bound);
      auto above = hn::Gt(v, zero), near = hn::Le(hn::Abs(v), bound);
      if constexpr (kFacet) {
        PlaneTerms(d, fkx, fa, fnz, fplane, x, s, zk, v, bound);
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
      bits.occluding |= o << k;
      bits.unsure |= u8 << k;
    }
    out[r] = bits;
  }
}

void RowTestRows(const RowTerms& t, const float* a_tangent, const float* a_facet, const float* z, size_t stride,
                 int rows, RowBits* out) {
  if (t.has_facet) RowTestPlanes<true>(t, a_tangent, a_facet, z, stride, rows, out);
  else RowTestPlanes<false>(t, a_tangent, a_facet, z, stride, rows, out);
}

const char* TargetName() { return hwy::TargetName(HWY_TARGET); }

}  // namespace assm::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace assm {
HWY_EXPORT(RowTestRows);
HWY_EXPORT(TargetName);

RowBits row_test(const RowTerms& terms, const float* z) {
  RowBits out;
  HWY_DYNAMIC_DISPATCH(RowTestRows)(terms, &terms.tangent.a, &terms.facet.a, z, 0, 1, &out);
  return out;
}

void row_test_rows(const RowTerms& terms, const float* a_tangent, const float* a_facet, const float* z,
                   size_t stride, int rows, RowBits* out) {
  HWY_DYNAMIC_DISPATCH(RowTestRows)(terms, a_tangent, a_facet, z, stride, rows, out);
}

const char* row_test_target() { return HWY_DYNAMIC_DISPATCH(TargetName)(); }

}  // namespace assm
#endif
