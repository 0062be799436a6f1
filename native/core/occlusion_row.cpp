// Highway's per-target compilation: this file includes itself once per
// SIMD target through foreach_target.h (see occlusion_row.h).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "core/occlusion_row.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include "core/occlusion_row.h"

#include <algorithm>
#include <cmath>
#include <cstring>

HWY_BEFORE_NAMESPACE();
namespace assm::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// A plane's terms over the rows of one call: per lane k, kx x_k and its
// rounding scale 1e-4 |kx x_k| (x_k = x_lo + k texel, shared by the rows),
// so a row adds only its own a.
struct LaneTerms {
  alignas(64) float kx_x[kRowSamples];
  alignas(64) float kx_x_err[kRowSamples];
};

template <class D>
void FillLaneTerms(D d, const RowPlane& p, float x_lo, float texel, size_t vectors, LaneTerms& out) {
  const size_t n = hn::Lanes(d);
  const auto eps = hn::Set(d, 1e-4f), kx = hn::Set(d, p.kx);
  for (size_t k = 0; k < vectors * n; k += n) {
    const auto x = hn::Add(hn::Set(d, x_lo), hn::Mul(hn::Iota(d, float(k)), hn::Set(d, texel)));
    const auto u = hn::Mul(kx, x);
    hn::Store(u, d, out.kx_x + k);
    hn::Store(hn::Mul(eps, hn::Abs(u)), d, out.kx_x_err + k);
  }
}

// One row's terms of a plane: the sample of depth z at lane k is above it
// where v > 0, and float may have decided that sign where |v| <= bound.
//   perspective:  v = z (kx x_k + (a - nz)) - plane
//   orthographic: v = (kx x_k + a) - nz z - plane
// The bound, 1e-4 (|z| (|kx x_k| + |a| + |nz|) + |plane|) (orthographic:
// |kx x_k| + |a| + |nz z| + |plane|), is at least 1e-4 times the terms'
// magnitudes, (|kx x_k + a| + |nz|) |z| + |plane|, and float's rounding of
// these few operations (and of the terms from double) is within 1e-6 of
// them: outside the bound float's sign is the exact one, whichever order
// the operations take.
template <class D, bool kOrtho>
struct RowPlaneTest {
  using V = hn::Vec<D>;
  RowPlaneTest(D d, const RowPlane& p, float a)
      : a_(hn::Set(d, kOrtho ? a : a - p.nz)),
        nz_(hn::Set(d, p.nz)),
        plane_(hn::Set(d, p.plane)),
        err_(hn::Set(d, 1e-4f * (std::fabs(a) + (kOrtho ? 0.0f : std::fabs(p.nz))))),
        nz_err_(hn::Set(d, 1e-4f * std::fabs(p.nz))),
        plane_err_(hn::Set(d, 1e-4f * std::fabs(p.plane))) {}
  // v and bound at the lanes k.. of depths z (|z| in z_abs).
  void operator()(D d, const LaneTerms& lanes, size_t k, V z, V z_abs, V& v, V& bound) const {
    const auto kx_x = hn::Load(d, lanes.kx_x + k), kx_x_err = hn::Load(d, lanes.kx_x_err + k);
    if constexpr (kOrtho) {
      v = hn::Sub(hn::Sub(hn::Add(kx_x, a_), hn::Mul(nz_, z)), plane_);
      bound = hn::Add(hn::Add(hn::Add(kx_x_err, err_), hn::Mul(nz_err_, z_abs)), plane_err_);
    } else {
      v = hn::Sub(hn::Mul(z, hn::Add(kx_x, a_)), plane_);
      bound = hn::Add(hn::Mul(z_abs, hn::Add(kx_x_err, err_)), plane_err_);
    }
  }
  V a_, nz_, plane_, err_, nz_err_, plane_err_;
};

// Rows r < rows of depths z + r stride, row r's planes' a in a_tangent[r]
// and a_facet[r]: the terms common to the rows are computed once.
template <bool kFacet, bool kOrtho>
void RowTestPlanes(const RowTerms& t, const float* a_tangent, const float* a_facet, const float* z, size_t stride,
                   int rows, RowBits* out) {
  const hn::ScalableTag<float> d;
  const size_t n = hn::Lanes(d);
  const size_t count = size_t(std::clamp(t.count, 0, kRowSamples)), vectors = (count + n - 1) / n;
  LaneTerms tangent, facet;
  FillLaneTerms(d, t.tangent, t.x_lo, t.texel, vectors, tangent);
  if constexpr (kFacet) FillLaneTerms(d, t.facet, t.x_lo, t.texel, vectors, facet);
  const auto z_limit = hn::Set(d, t.z_limit), zero = hn::Zero(d);
  for (int r = 0; r < rows; ++r) {
    const float* zr = z + size_t(r) * stride;
    const RowPlaneTest<decltype(d), kOrtho> tangent_test(d, t.tangent, a_tangent[r]);
    const RowPlaneTest<decltype(d), kOrtho> facet_test(d, t.facet, kFacet ? a_facet[r] : 0.0f);
    RowBits bits;
    for (size_t k = 0; k < count; k += n) {
      const auto zk = hn::LoadU(d, zr + k), z_abs = hn::Abs(zk);
      auto v = zero, bound = zero;
      tangent_test(d, tangent, k, zk, z_abs, v, bound);
      auto above = hn::Gt(v, zero), near = hn::Le(hn::Abs(v), bound);
      if constexpr (kFacet) {
        facet_test(d, facet, k, zk, z_abs, v, bound);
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
  if (t.ortho) {
    if (t.has_facet) RowTestPlanes<true, true>(t, a_tangent, a_facet, z, stride, rows, out);
    else RowTestPlanes<false, true>(t, a_tangent, a_facet, z, stride, rows, out);
  } else {
    if (t.has_facet) RowTestPlanes<true, false>(t, a_tangent, a_facet, z, stride, rows, out);
    else RowTestPlanes<false, false>(t, a_tangent, a_facet, z, stride, rows, out);
  }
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
