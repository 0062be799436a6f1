// Section 5.2 on the CPU: the dithering pattern, eq. (4)-(6), the
// discontinuity buffer and the pull-push reconstruction against their
// definitions (no GL).
#include "core/pull_push.h"
#include "core/screen_selection.h"
#include "shaders/gpu_types.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

using namespace assm;

TEST(DitherPatternTest, MatchesFigure9) {
  // Figure 9's 4x4 pattern (rows top to bottom), its +inf at (2, 2); ours
  // has the +inf at the tile origin, i.e. the same pattern shifted by (2, 2).
  const double I = INFINITY;
  const double fig[4][4] = {{8, 1, 4, 1}, {1, 2, 1, 2}, {4, 1, I, 1}, {1, 2, 1, 2}};
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) EXPECT_EQ(dither_pattern(i + 2, j + 2, 4), fig[j][i]) << i << "," << j;
}

TEST(DitherPatternTest, DensityFallsAsTheSquareOfTheSpacing) {
  for (int h : {2, 4, 8, 16}) {
    // Pixels with value >= 2^m: a fraction 2^-m of the tile (the origin's
    // +inf counted in every one).
    for (int m = 0; (1 << m) < h * h; ++m) {
      int n = 0;
      for (int j = 0; j < h; ++j)
        for (int i = 0; i < h; ++i) n += dither_pattern(i, j, h) >= double(1 << m);
      EXPECT_EQ(n, h * h >> m) << "h " << h << " m " << m;
    }
    EXPECT_TRUE(std::isinf(dither_pattern(0, 0, h)));
    EXPECT_TRUE(std::isinf(dither_pattern(3 * h, 5 * h, h)));  // tiles repeat
  }
}

TEST(ScreenSelectionTest, Equations4To6) {
  // Eq. (4): a 1 m light, occluder 2 m and receiver 3 m from it: 0.5 m.
  EXPECT_DOUBLE_EQ(penumbra_object_size(1.0, 3.0, 2.0), 0.5);
  // ... and from eq. (1)'s kernel: w_k = w_l r / (2 tan) (1/z_min - 1/z_p)
  // texels (1/2 - 1/3 with r = 600, tan = 0.5: 100 texels) gives it back.
  EXPECT_NEAR(kernel_penumbra_size(100.0, 3.0, 0.5, 600), 0.5, 1e-12);
  // Eq. (5): 0.5 m at 5 m with 600 px per unit at unit depth, facing: 60 px;
  // at 60 degrees from the view direction half of it.
  EXPECT_DOUBLE_EQ(penumbra_screen_size(0.5, 600.0, 5.0, 1.0), 60.0);
  EXPECT_NEAR(penumbra_screen_size(0.5, 600.0, 5.0, std::cos(M_PI / 3)), 30.0, 1e-9);
  // Eq. (6) with s_min 16 and figure 9's pattern: below s_min every pixel;
  // between s_min and sqrt(2) s_min those of value >= 2; beyond 2 sqrt(2)
  // s_min the +inf pixel only.
  int all = 0, half = 0, one = 0;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      all += selected_by_pattern(15.9, 16.0, i, j, 4);
      half += selected_by_pattern(20.0, 16.0, i, j, 4);
      one += selected_by_pattern(100.0, 16.0, i, j, 4);
    }
  EXPECT_EQ(all, 16);
  EXPECT_EQ(half, 8);
  EXPECT_EQ(one, 1);
}

TEST(DiscontinuityTest, MarksDepthNormalAndCoverageEdgesWidened) {
  const int w = 40, h = 20;
  std::vector<float> depth(size_t(w * h)), normal(size_t(3 * w * h));
  // A tilted plane (smooth depth), a step in depth at x = 10, a crease in
  // normals at x = 20, no surface from x = 30.
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t i = size_t(y * w + x);
      depth[i] = x >= 30 ? 0.0f : 5.0f + 0.005f * float(x) + (x >= 10 ? 1.0f : 0.0f);
      normal[3 * i + 2] = 1.0f;
      if (x >= 20) normal[3 * i] = 1.0f, normal[3 * i + 2] = 0.0f;
    }
  const std::vector<uint8_t> none = discontinuity_mask(depth, normal, w, h, 0);
  const std::vector<uint8_t> wide = discontinuity_mask(depth, normal, w, h, 3);
  const auto at = [&](const std::vector<uint8_t>& m, int x) { return int(m[size_t(10 * w + x)]); };
  EXPECT_EQ(at(none, 5), 0);  // the tilted plane is smooth
  EXPECT_EQ(at(none, 9) + at(none, 10), 2);
  EXPECT_EQ(at(none, 19) + at(none, 20), 2);
  EXPECT_EQ(at(none, 29) + at(none, 30), 2);
  EXPECT_EQ(at(none, 15), 0);
  EXPECT_EQ(at(wide, 6), 1);  // 9 - 3
  EXPECT_EQ(at(wide, 5), 0);
  EXPECT_EQ(at(wide, 13), 1);  // 10 + 3
  EXPECT_EQ(at(wide, 14), 0);
}

TEST(PullPushTest, HandComputedRow) {
  // 4 x 1 with the ends known: level 1 is (1, 0) of weight 1 each, level 2
  // 0.5; pushing back, the gaps get level 1's bilinear values at x = 0.25
  // and 0.75 of the way.
  const std::vector<float> v = pull_push({1, 7, 7, 0}, {1, 0, 0, 1}, 4, 1);
  ASSERT_EQ(v.size(), 4u);
  EXPECT_FLOAT_EQ(v[0], 1.0f);
  EXPECT_FLOAT_EQ(v[1], 0.75f);
  EXPECT_FLOAT_EQ(v[2], 0.25f);
  EXPECT_FLOAT_EQ(v[3], 0.0f);
}

TEST(PullPushTest, KeepsKnownPixelsAndFillsGapsWithinTheirRange) {
  const int w = 37, h = 23;  // odd sizes: levels round up
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> U(0.2f, 0.9f);
  std::vector<float> v(size_t(w * h)), wt(v.size());
  for (size_t i = 0; i < v.size(); ++i) {
    v[i] = U(rng);
    wt[i] = (i % 11 == 0 || i % 7 == 3) ? 1.0f : 0.0f;
    if (wt[i] == 0.0f) v[i] = -5.0f;  // gaps hold garbage that must not leak
  }
  const std::vector<float> out = pull_push(v, wt, w, h);
  for (size_t i = 0; i < v.size(); ++i) {
    if (wt[i] > 0.0f) {
      EXPECT_EQ(out[i], v[i]);
    }
    EXPECT_GE(out[i], 0.2f - 1e-6f);
    EXPECT_LE(out[i], 0.9f + 1e-6f);
  }
  // A constant field is reconstructed exactly, from a single known pixel too.
  std::vector<float> one(v.size(), 0.0f), c(v.size(), 0.3f);
  one[size_t(5 * w + 30)] = 1.0f;
  for (const float x : pull_push(c, one, w, h)) EXPECT_NEAR(x, 0.3f, 1e-6f);
}

}  // namespace
