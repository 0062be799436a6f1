// The contour walk's SIMD row test (core/occlusion_row.h) on every SIMD
// target this CPU has: the same bits as the scalar single-precision test,
// so the walk's result does not depend on the machine.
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
  const float ortho = t.ortho ? 1.0f : 0.0f, persp = t.ortho ? 0.0f : 1.0f;
  for (int k = 0; k < kRowSamples; ++k) {
    const float x = t.x_lo + float(k) * t.texel, s = ortho + persp * z[k];
    const float u = (t.kx * x + t.a) * s, w = t.nz * z[k], v = u - w - t.plane;
    const bool closer = z[k] < t.z_limit;
    const float bound = 1e-4f * (std::fabs(u) + std::fabs(w) + std::fabs(t.plane));
    if (closer && v > 0.0f) out.occluding |= std::uint64_t(1) << k;
    if (closer && std::fabs(v) <= bound) out.unsure |= std::uint64_t(1) << k;
  }
  return out;
}

TEST(OcclusionRowTest, EverySimdTargetGivesTheScalarBits) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f), depth(0.5f, 20.0f);
  const std::vector<int64_t> targets = hwy::SupportedAndGeneratedTargets();
  ASSERT_FALSE(targets.empty());
  int occluding = 0, clear = 0, unsure = 0;
  for (const int64_t target : targets) {
    hwy::SetSupportedTargetsForTest(target);
    EXPECT_STREQ(row_test_target(), hwy::TargetName(target));
    std::mt19937 rows(11);  // the same rows on every target
    for (int row = 0; row < 400; ++row) {
      const bool ortho = row % 4 == 0;
      const float texel = 2.0f / 2048.0f;
      // A plane through a receiver near the row: about half the samples on each side.
      const RowTerms t{unit(rows), unit(rows), -std::abs(unit(rows)) - 0.1f, 0.0f, texel,
                       unit(rows), depth(rows), ortho};
      RowTerms terms = t;
      alignas(64) float z[kRowSamples];
      for (float& d : z) d = depth(rows);
      if (row % 7 == 0) z[row % kRowSamples] = INFINITY;  // outside the map
      // A plane through the middle sample: its neighbours are near the boundary.
      const float xm = t.x_lo + 32.0f * texel, sm = ortho ? 1.0f : z[32];
      terms.plane = (t.kx * xm + t.a) * sm - t.nz * z[32];
      const RowBits got = row_test(terms, z), want = scalar_row(terms, z);
      EXPECT_EQ(got.occluding, want.occluding) << hwy::TargetName(target) << " row " << row;
      EXPECT_EQ(got.unsure, want.unsure) << hwy::TargetName(target) << " row " << row;
      occluding += std::popcount(got.occluding);
      clear += kRowSamples - std::popcount(got.occluding);
      unsure += std::popcount(got.unsure);
    }
  }
  hwy::SetSupportedTargetsForTest(0);
  // The rows test both outcomes, and the boundary (the samples at the plane).
  EXPECT_GT(occluding, 1000);
  EXPECT_GT(clear, 1000);
  EXPECT_GT(unsure, 0);
}

}  // namespace
}  // namespace assm
