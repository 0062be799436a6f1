// Section 5.2's pull-push reconstruction (core/pull_push.h) against its
// definition and hand-computed values (no GL).
#include "core/pull_push.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace {

using namespace assm;

TEST(PullPushTest, HandComputedRow) {
  // 4 x 1 with the ends known. Each end is under a tent weight of 3/4 x
  // 3/4 (the row's only y tap is the 3/4 one): level 1 is (1, 0) of weight
  // 9/16 each, level 2 the mean 1/2. Pushing back, level 1 becomes
  // (9/16 + 7/32, 7/32) = (25/32, 7/32), and the gaps its bilinear values
  // a quarter and three quarters of the way: 41/64 and 23/64, near the
  // ramp's 2/3 and 1/3.
  const std::vector<float> v = pull_push({1, 7, 7, 0}, {1, 0, 0, 1}, 4, 1);
  ASSERT_EQ(v.size(), 4u);
  EXPECT_FLOAT_EQ(v[0], 1.0f);
  EXPECT_FLOAT_EQ(v[1], 41.0f / 64.0f);
  EXPECT_FLOAT_EQ(v[2], 23.0f / 64.0f);
  EXPECT_FLOAT_EQ(v[3], 0.0f);
}

TEST(PullPushTest, ARampIsRebuiltWhereverTheSamplesFall) {
  // Samples every other pixel each way of a linear ramp, on the even or on
  // the odd pixels: away from the borders the gaps get the ramp back (to
  // float rounding) either way, so the reconstruction does not depend on
  // how the samples sit on the pyramid's 2x2 grid.
  const int w = 32, h = 32;
  for (int offset : {0, 1}) {
    std::vector<float> v(size_t(w * h)), wt(v.size(), 0.0f);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        v[size_t(y * w + x)] = 0.01f * float(x) + 0.02f * float(y);
        if (x % 2 == offset && y % 2 == offset) wt[size_t(y * w + x)] = 1.0f;
      }
    const std::vector<float> out = pull_push(v, wt, w, h);
    for (int y = 4; y < h - 4; ++y)
      for (int x = 4; x < w - 4; ++x) EXPECT_NEAR(out[size_t(y * w + x)], v[size_t(y * w + x)], 1e-5f) << x << "," << y;
  }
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

// The pull's taps inside the fine level skip its bounds tests: the result
// is the header's definition to the bit (every tap bounds-tested, summed in
// the same order), for odd and even sizes and any origin, where the fast
// interior is empty, one texel wide or most of the level.
TEST(PullPushTest, ThePullsInteriorIsItsDefinitionToTheBit) {
  constexpr float kTent[4] = {0.25f, 0.75f, 0.75f, 0.25f};
  struct Level {
    int w, h;
    glm::ivec2 o;
    std::vector<float> v, wt;
  };
  const auto reference = [&](std::vector<float> v, const std::vector<float>& wt, int w, int h, glm::ivec2 origin) {
    std::vector<Level> levels{{w, h, origin, v, wt}};
    while (levels.back().o.x + levels.back().w > 1 || levels.back().o.y + levels.back().h > 1) {
      const Level& f = levels.back();
      Level c{(f.o.x + f.w + 1) / 2, (f.o.y + f.h + 1) / 2, glm::ivec2(0), {}, {}};
      for (int y = 0; y < c.h; ++y)
        for (int x = 0; x < c.w; ++x) {
          float sw = 0.0f, sv = 0.0f;
          for (int dy = -1; dy <= 2; ++dy)
            for (int dx = -1; dx <= 2; ++dx) {
              const int fx = 2 * x + dx - f.o.x, fy = 2 * y + dy - f.o.y;
              if (fx < 0 || fy < 0 || fx >= f.w || fy >= f.h) continue;
              const float t = kTent[dx + 1] * kTent[dy + 1] * f.wt[size_t(fy * f.w + fx)];
              sw += t;
              sv += t * f.v[size_t(fy * f.w + fx)];
            }
          c.v.push_back(sw > 0.0f ? sv / sw : 0.0f);
          c.wt.push_back(std::min(sw, 1.0f));
        }
      levels.push_back(std::move(c));
    }
    for (size_t l = levels.size() - 1; l-- > 0;) {
      Level& f = levels[l];
      const Level& c = levels[l + 1];
      const auto cv = [&](int x, int y) {
        return c.v[size_t(std::clamp(y, 0, c.h - 1) * c.w + std::clamp(x, 0, c.w - 1))];
      };
      for (int y = 0; y < f.h; ++y)
        for (int x = 0; x < f.w; ++x) {
          const size_t i = size_t(y * f.w + x);
          if (f.wt[i] >= 1.0f) continue;
          const float cx = (float(x + f.o.x) + 0.5f) * 0.5f - 0.5f, cy = (float(y + f.o.y) + 0.5f) * 0.5f - 0.5f;
          const int x0 = int(std::floor(cx)), y0 = int(std::floor(cy));
          const float fx = cx - float(x0), fy = cy - float(y0);
          const float up = (1 - fy) * ((1 - fx) * cv(x0, y0) + fx * cv(x0 + 1, y0)) +
                           fy * ((1 - fx) * cv(x0, y0 + 1) + fx * cv(x0 + 1, y0 + 1));
          f.v[i] = f.wt[i] * f.v[i] + (1.0f - f.wt[i]) * up;
        }
    }
    return levels[0].v;
  };
  std::mt19937 rng(29);
  std::uniform_real_distribution<float> U(0.0f, 1.0f);
  int compared = 0;
  for (const glm::ivec2 size : {glm::ivec2(1, 1), glm::ivec2(2, 3), glm::ivec2(3, 2), glm::ivec2(5, 4),
                                glm::ivec2(6, 7), glm::ivec2(37, 23), glm::ivec2(64, 31)})
    for (const glm::ivec2 origin : {glm::ivec2(0), glm::ivec2(1, 0), glm::ivec2(0, 3), glm::ivec2(7, 5)}) {
      std::vector<float> v(size_t(size.x * size.y)), wt(v.size());
      for (size_t i = 0; i < v.size(); ++i) {
        v[i] = U(rng);
        wt[i] = U(rng) < 0.3f ? 1.0f : U(rng) < 0.2f ? U(rng) : 0.0f;
      }
      const std::vector<float> want = reference(v, wt, size.x, size.y, origin);
      const std::vector<float> got = pull_push(v, wt, size.x, size.y, origin);
      ASSERT_EQ(got.size(), want.size());
      for (size_t i = 0; i < got.size(); ++i) ASSERT_EQ(got[i], want[i]) << size.x << "x" << size.y << " " << i;
      ++compared;
    }
  EXPECT_EQ(compared, 28);
}

}  // namespace
