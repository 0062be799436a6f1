#pragma once
// The contour walk's sample test (section 4.1, figure 4) for one receiver
// and map: Receiver::occluded_by with the receiver's terms hoisted out of
// the kernel walk, a row or a band of rows at a time in SIMD
// (core/occlusion_row.h). Part of soft_visibility.cpp, not of the core's
// interface.
#include "core/occlusion_row.h"
#include "core/visibility_terms.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace assm::detail {

// Block rows per band that the walk skips by the HSM at once.
inline constexpr int kBand = 8;

// Receiver::occluded_by for one receiver and map with the receiver's terms
// hoisted out of the kernel walk (the CPU backend's hot loop): the sample of
// depth z at texel (i, j), s = (x tan z', y tan z', -z) with z' = z (1 for
// an orthographic map), occludes p when z < z_p - bias and n.(s - p) > bias,
// that is (n_x tan x + n_y tan y) z' - n_z z > bias + n.p, and the same
// with the facet's normal where p has one.
class OcclusionTest {
 public:
  OcclusionTest(const ShadowMapData& sm, const Receiver& r)
      : depth_(sm.depth.data()), res_(sm.resolution), ortho_(sm.orthographic), z_limit_(-r.p.z - r.bias),
        tangent_(sm, r, r.n), facet_(sm, r, r.facet), has_facet_(r.has_facet()), texel_(2.0 / sm.resolution),
        z_limit_f_(float_above(z_limit_)) {}
  bool operator()(int i, int j) const {
    if (unsigned(i) >= unsigned(res_) || unsigned(j) >= unsigned(res_)) return false;  // +inf outside
    const double z = depth_[size_t(j) * size_t(res_) + size_t(i)];
    if (!(z < z_limit_)) return false;
    return above(i, j, z);
  }
  // Whether the sample of texel (i, j) at depth z is above p's tangent plane
  // and, where p has one, its facet's.
  bool above(int i, int j, double z) const {
    const double x = (i + 0.5) * texel_ - 1.0, y = (j + 0.5) * texel_ - 1.0;  // NDC of the texel centre
    const double zs = ortho_ ? 1.0 : z;
    return tangent_.above(x, y, z, zs) && (!has_facet_ || facet_.above(x, y, z, zs));
  }
  double z_limit() const { return z_limit_; }
  // Whether every sample of texels [lo, hi] at a depth within [z_lo, z_hi]
  // is above p's planes: n.(s - p) is multilinear in x, y and depth, so
  // the box's 8 corners bound it (for the facet's plane too).
  bool box_above(glm::ivec2 lo, glm::ivec2 hi, double z_lo, double z_hi) const {
    if (!(z_lo > 0.0)) {
      for (int k = 0; k < 8; ++k)
        if (!above((k & 1) ? hi.x : lo.x, (k & 2) ? hi.y : lo.y, (k & 4) ? z_hi : z_lo)) return false;
      return true;
    }
    // At a positive depth the term's least value over x and y is at the
    // corner its slopes pick, whatever the depth: two corners each.
    const Box b = box(lo, hi);
    const auto lowest = [&](const Plane& m) { return corner_at(m, b, z_lo, -1.0) && corner_at(m, b, z_hi, -1.0); };
    return lowest(tangent_) && (!has_facet_ || lowest(facet_));
  }
  // Whether no sample of texels [lo, hi] at a depth within [z_lo, z_hi] is
  // above p's tangent plane or, where p has one, none above its facet's:
  // then none occludes (box_above's corners bound the planes' terms).
  bool box_below(glm::ivec2 lo, glm::ivec2 hi, double z_lo, double z_hi) const {
    if (z_lo > 0.0) {  // the greatest term at the corner the slopes pick (box_above)
      const Box b = box(lo, hi);
      const auto highest = [&](const Plane& m) { return !corner_at(m, b, z_lo, 1.0) && !corner_at(m, b, z_hi, 1.0); };
      return highest(tangent_) || (has_facet_ && highest(facet_));
    }
    bool tangent_below = true, facet_below = has_facet_;
    for (int k = 0; k < 8; ++k) {
      const double x = (((k & 1) ? hi.x : lo.x) + 0.5) * texel_ - 1.0, y = (((k & 2) ? hi.y : lo.y) + 0.5) * texel_ - 1.0;
      const double z = (k & 4) ? z_hi : z_lo, zs = ortho_ ? 1.0 : z;
      tangent_below = tangent_below && !tangent_.above(x, y, z, zs);
      facet_below = facet_below && !facet_.above(x, y, z, zs);
    }
    return tangent_below || facet_below;
  }
  // The test's bits for samples (x0 + k, j), k < count <= 64, as bit k.
  // The row is tested in float (row_test, in SIMD); the samples whose
  // tangent-plane term is within float's rounding of zero are tested again
  // in double, so the bits are exactly operator()'s.
  std::uint64_t row_bits(int x0, int count, int j) const {
    if (unsigned(j) >= unsigned(res_)) return 0u;
    const int lo = std::max(x0, 0), hi = std::min(x0 + count, res_), n = hi - lo;
    if (n <= 0) return 0u;
    const float* row = depth_ + size_t(j) * size_t(res_) + lo;
    RowTerms terms = row_terms(lo, n, j);
    RowBits row_bits;
    if (lo + kRowSamples <= res_) {
      row_bits = row_test(terms, row);  // samples past n are the row's own: masked off below
    } else {
      alignas(64) float padded[kRowSamples];
      std::copy(row, row + n, padded);
      std::fill(padded + n, padded + kRowSamples, kInf);
      row_bits = row_test(terms, padded);
    }
    return settle(row_bits, lo, n, j, row) << (lo - x0);
  }
  // row_bits of rows j0 .. j1 (at most kBand + 1 of them) into out[j - j0],
  // the rows inside the map tested in one call (row_test_rows).
  void band_bits(int x0, int count, int j0, int j1, std::uint64_t* out) const {
    const int lo = std::max(x0, 0), hi = std::min(x0 + count, res_), n = hi - lo;
    const int a = std::max(j0, 0), b = std::min(j1, res_ - 1);
    std::fill(out, out + (j1 - j0 + 1), std::uint64_t(0));
    if (n <= 0 || a > b) return;
    if (lo + kRowSamples > res_) {  // the map's last columns: padded rows, one at a time
      for (int j = a; j <= b; ++j) out[j - j0] = row_bits(x0, count, j);
      return;
    }
    const int rows = b - a + 1;
    std::array<float, kBand + 1> a_tangent{}, a_facet{};
    for (int r = 0; r < rows; ++r) {
      const double y = (a + r + 0.5) * texel_ - 1.0;
      a_tangent[size_t(r)] = tangent_.row(y).a;
      if (has_facet_) a_facet[size_t(r)] = facet_.row(y).a;
    }
    const float* first = depth_ + size_t(a) * size_t(res_) + lo;
    std::array<RowBits, kBand + 1> bits;
    row_test_rows(row_terms(lo, n, a), a_tangent.data(), a_facet.data(), first, size_t(res_), rows, bits.data());
    for (int r = 0; r < rows; ++r)
      out[a + r - j0] = settle(bits[size_t(r)], lo, n, a + r, first + size_t(r) * size_t(res_)) << (lo - x0);
  }

 private:
  // m.(s - p) > bias for the plane of normal m through p, as
  // (m_x tan x + m_y tan y) z' - m_z z > bias + m.p.
  struct Plane {
    Plane(const ShadowMapData& sm, const Receiver& r, const glm::dvec3& m)
        : kx(m.x * sm.tan_half), ky(m.y * sm.tan_half), nz(m.z), plane(r.bias + glm::dot(m, r.p)) {}
    bool above(double x, double y, double z, double zs) const { return (kx * x + ky * y) * zs - nz * z > plane; }
    RowPlane row(double y) const { return {float(kx), float(ky * y), float(nz), float(plane)}; }
    double kx, ky, nz, plane;
  };

  // The NDC of the texel centres bounding [lo, hi].
  struct Box {
    double x0, x1, y0, y1;
  };
  Box box(glm::ivec2 lo, glm::ivec2 hi) const {
    return {(lo.x + 0.5) * texel_ - 1.0, (hi.x + 0.5) * texel_ - 1.0, (lo.y + 0.5) * texel_ - 1.0,
            (hi.y + 0.5) * texel_ - 1.0};
  }
  // Plane m's test at depth z > 0 at the box's corner where its term is
  // greatest (toward = 1) or least (-1): the slopes of (k_x x + k_y y) z'
  // pick it.
  bool corner_at(const Plane& m, const Box& b, double z, double toward) const {
    const double x = toward * m.kx > 0.0 ? b.x1 : b.x0, y = toward * m.ky > 0.0 ? b.y1 : b.y0;
    return m.above(x, y, z, ortho_ ? 1.0 : z);
  }

  // Row j's terms for its samples lo .. lo + n - 1.
  RowTerms row_terms(int lo, int n, int j) const {
    const double y = (j + 0.5) * texel_ - 1.0;
    RowTerms terms{tangent_.row(y), float(texel_), float((lo + 0.5) * texel_ - 1.0), z_limit_f_, ortho_};
    if (has_facet_) terms.facet = facet_.row(y), terms.has_facet = true;
    terms.count = n;
    return terms;
  }
  // A row's float bits with its first n samples kept and the unsure ones
  // tested again in double.
  std::uint64_t settle(const RowBits& row_bits, int lo, int n, int j, const float* row) const {
    const std::uint64_t first_n = n == 64 ? ~std::uint64_t(0) : (std::uint64_t(1) << n) - 1u;
    std::uint64_t bits = row_bits.occluding & first_n, recheck = row_bits.unsure & first_n;
    for (; recheck != 0u; recheck &= recheck - 1u) {
      const int k = std::countr_zero(recheck);
      const std::uint64_t one = std::uint64_t(1) << k;
      bits = above(lo + k, j, row[k]) ? bits | one : bits & ~one;
    }
    return bits;
  }

  const float* depth_;
  int res_;
  bool ortho_;
  double z_limit_;
  Plane tangent_, facet_;
  bool has_facet_;
  double texel_;
  float z_limit_f_;  // the least float >= z_limit_: z < it exactly when z < z_limit_

  static float float_above(double v) {
    const float f = float(v);
    return double(f) < v ? std::nextafter(f, std::numeric_limits<float>::infinity()) : f;
  }
};

}  // namespace assm::detail
