// The contour walk's SIMD row test (core/occlusion_row.h) on every SIMD
// target this CPU has: the same bits as the scalar single-precision test,
// with the tangent plane alone and with a facet's plane too, so the walk's
// result does not depend on the machine; and where the test is sure, the
// bits of the same test in double.
#include "core/occlusion_row.h"

#include <gtest/gtest.h>
#include <hwy/targets.h>

#include <cmath>
#include <random>

namespace assm {
namespace {

// The test of occlusion_row.h in scalar float, in the same order.
RowBits scalar_row(const RowTerms& t, const float* z) {
  RowBits out;
  for (int k = 0; k < kRowSamples; ++k) {
    const float x = t.x_lo + float(k) * t.texel;
    bool above = true, near = false;
    for (const RowPlane* p : {&t.tangent, t.has_facet ? &t.facet : nullptr}) {
      if (!p) continue;
      const float kx_x = p->kx * x, kx_x_err = 1e-4f * std::fabs(kx_x);
      float v, bound;
      if (t.ortho) {
        v = ((kx_x + p->a) - p->nz * z[k]) - p->plane;
        bound = ((kx_x_err + 1e-4f * std::fabs(p->a)) + 1e-4f * std::fabs(p->nz) * std::fabs(z[k])) +
                1e-4f * std::fabs(p->plane);
      } else {
        v = z[k] * (kx_x + (p->a - p->nz)) - p->plane;
        bound = std::fabs(z[k]) * (kx_x_err + 1e-4f * (std::fabs(p->a) + std::fabs(p->nz))) +
                1e-4f * std::fabs(p->plane);
      }
      above = above && v > 0.0f;
      near = near || std::fabs(v) <= bound;
    }
    const bool closer = z[k] < t.z_limit;
    if (closer && above) out.occluding |= std::uint64_t(1) << k;
    if (closer && near) out.unsure |= std::uint64_t(1) << k;
  }
  return out;
}

// The same test in double, of the same terms: whether the sample occludes.
bool exact_occludes(const RowTerms& t, const float* z, int k) {
  const double x = double(t.x_lo) + double(k) * double(t.texel), zs = t.ortho ? 1.0 : double(z[k]);
  bool above = true;
  for (const RowPlane* p : {&t.tangent, t.has_facet ? &t.facet : nullptr})
    if (p) above = above && (double(p->kx) * x + double(p->a)) * zs - double(p->nz) * double(z[k]) > double(p->plane);
  return z[k] < t.z_limit && above;
}

// A plane through sample k of the row (its neighbours near the boundary).
RowPlane plane_through(RowPlane p, const RowTerms& t, const float* z, int k) {
  const float xm = t.x_lo + float(k) * t.texel, sm = t.ortho ? 1.0f : z[k];
  p.plane = (p.kx * xm + p.a) * sm - p.nz * z[k];
  return p;
}

// f(target) with the row test dispatched to each SIMD target this CPU has
// and Highway was built for; the usual dispatch restored after.
template <class F>
void on_every_target(F&& f) {
  const std::vector<int64_t> targets = hwy::SupportedAndGeneratedTargets();
  ASSERT_FALSE(targets.empty());
  for (const int64_t target : targets) {
    hwy::SetSupportedTargetsForTest(target);
    f(target);
  }
  hwy::SetSupportedTargetsForTest(0);
}

TEST(OcclusionRowTest, EverySimdTargetGivesTheScalarBits) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f), depth(0.5f, 20.0f);
  int occluding = 0, clear = 0, unsure = 0, facet_cleared = 0;
  on_every_target([&](int64_t target) {
    EXPECT_STREQ(row_test_target(), hwy::TargetName(target));
    std::mt19937 rows(11);  // the same rows on every target
    for (int row = 0; row < 400; ++row) {
      const bool ortho = row % 4 == 0;
      const float texel = 2.0f / 2048.0f;
      const RowPlane tangent{unit(rows), unit(rows), -std::abs(unit(rows)) - 0.1f, 0.0f};
      RowTerms terms{tangent, texel, unit(rows), depth(rows), ortho};
      alignas(64) float z[kRowSamples];
      for (float& d : z) d = depth(rows);
      if (row % 7 == 0) z[row % kRowSamples] = INFINITY;  // outside the map
      // A plane through the middle sample; every other row a facet's plane
      // too, tilted from it and through a sample further on.
      terms.tangent = plane_through(tangent, terms, z, 32);
      if (row % 2 == 1) {
        const RowPlane tilt{tangent.kx + 0.3f * unit(rows), tangent.a + 0.3f * unit(rows), tangent.nz, 0.0f};
        terms.facet = plane_through(tilt, terms, z, 40);
        terms.has_facet = true;
      }
      const RowBits got = row_test(terms, z), want = scalar_row(terms, z);
      EXPECT_EQ(got.occluding, want.occluding) << hwy::TargetName(target) << " row " << row;
      EXPECT_EQ(got.unsure, want.unsure) << hwy::TargetName(target) << " row " << row;
      // Where float is sure, it decides as double does (the walk retests
      // only the unsure samples in double).
      for (int k = 0; k < kRowSamples; ++k) {
        if (got.unsure >> k & 1u) continue;
        EXPECT_EQ(bool(got.occluding >> k & 1u), exact_occludes(terms, z, k))
            << hwy::TargetName(target) << " row " << row << " sample " << k;
      }
      if (terms.has_facet) {
        RowTerms tangent_only = terms;
        tangent_only.has_facet = false;
        facet_cleared += std::popcount(row_test(tangent_only, z).occluding & ~got.occluding);
      }
      occluding += std::popcount(got.occluding);
      clear += kRowSamples - std::popcount(got.occluding);
      unsure += std::popcount(got.unsure);
    }
  });
  // The rows test both outcomes, and the boundary (the samples at the plane),
  // and the facet's plane clears samples above the tangent plane.
  EXPECT_GT(facet_cleared, 1000);
  EXPECT_GT(occluding, 1000);
  EXPECT_GT(clear, 1000);
  EXPECT_GT(unsure, 0);
}

// A row cut short (RowTerms::count, the kernel's width) gives the full
// row's bits on its samples, on every target.
TEST(OcclusionRowTest, AShortRowGivesTheFullRowsBits) {
  std::mt19937 rows(5);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f), depth(0.5f, 20.0f);
  int compared = 0;
  on_every_target([&](int64_t target) {
    for (int row = 0; row < 100; ++row) {
      RowTerms terms{{unit(rows), unit(rows), -std::abs(unit(rows)) - 0.1f, 0.0f}, 2.0f / 2048.0f, unit(rows), 10.0f,
                     false};
      alignas(64) float z[kRowSamples];
      for (float& d : z) d = depth(rows);
      terms.tangent = plane_through(terms.tangent, terms, z, row % kRowSamples);
      const RowBits full = row_test(terms, z);
      for (const int count : {1, 7, 8, 9, 17, 33, 44, 63}) {
        terms.count = count;
        const RowBits cut = row_test(terms, z);
        const std::uint64_t mask = (std::uint64_t(1) << count) - 1u;
        EXPECT_EQ(cut.occluding & mask, full.occluding & mask) << hwy::TargetName(target) << " count " << count;
        EXPECT_EQ(cut.unsure & mask, full.unsure & mask) << hwy::TargetName(target) << " count " << count;
        compared += std::popcount(full.occluding & mask);
      }
      terms.count = kRowSamples;
    }
  });
  EXPECT_GT(compared, 1000);  // the rows hold occluding samples to compare
}

// A band of rows in one call (row_test_rows, the walk's) gives each row the
// bits row_test gives it alone, its own a terms and depths, on every target.
TEST(OcclusionRowTest, ABandOfRowsGivesEachRowsBits) {
  constexpr int kRows = 9, kStride = 80;  // rows of a map wider than 64 samples
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f), depth(0.5f, 20.0f);
  int compared = 0;
  on_every_target([&](int64_t target) {
    for (int band = 0; band < 60; ++band) {
      RowTerms terms{{unit(rng), 0.0f, -std::abs(unit(rng)) - 0.1f, 0.0f}, 2.0f / 2048.0f, unit(rng), 10.0f,
                     band % 3 == 0};
      terms.count = 17 + band % 48;
      if (band % 2 == 1) {
        terms.facet = {unit(rng), 0.0f, -std::abs(unit(rng)) - 0.1f, 0.0f};
        terms.has_facet = true;
      }
      std::vector<float> z(size_t(kRows) * kStride);
      for (float& d : z) d = depth(rng);
      float a_tangent[kRows], a_facet[kRows];
      for (int r = 0; r < kRows; ++r) {
        // Planes through a sample of each row, so that rows hold both outcomes.
        const RowTerms row = [&] {
          RowTerms t = terms;
          t.tangent.a = unit(rng);
          t.tangent = plane_through(t.tangent, t, &z[size_t(r) * kStride], (r * 7) % terms.count);
          t.facet.a = unit(rng);
          if (t.has_facet) t.facet.plane = t.tangent.plane - 0.01f;
          return t;
        }();
        a_tangent[r] = row.tangent.a;
        a_facet[r] = row.facet.a;
        if (r == 0) terms.tangent.plane = row.tangent.plane, terms.facet.plane = row.facet.plane;
      }
      RowBits bits[kRows];
      row_test_rows(terms, a_tangent, a_facet, z.data(), kStride, kRows, bits);
      for (int r = 0; r < kRows; ++r) {
        RowTerms alone = terms;
        alone.tangent.a = a_tangent[r];
        alone.facet.a = a_facet[r];
        const RowBits want = row_test(alone, &z[size_t(r) * kStride]);
        EXPECT_EQ(bits[r].occluding, want.occluding) << hwy::TargetName(target) << " band " << band << " row " << r;
        EXPECT_EQ(bits[r].unsure, want.unsure) << hwy::TargetName(target) << " band " << band << " row " << r;
        compared += std::popcount(want.occluding);
      }
    }
  });
  EXPECT_GT(compared, 1000);  // the rows hold occluding samples to compare
}

}  // namespace
}  // namespace assm
