// Section 5.1's continuous level on the CPU (the GPU twin is
// light_levels.glsl): z_occ and lambda on synthetic maps (no GL needed).
#include "core/soft_visibility.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace {

using namespace assm;

// A floor at depth z_f under a plate (depth 2.7) and a small tower top near
// the light (depth 0.8), seen by a 512^2 map (tan 1).
struct TowerAndPlate {
  static constexpr double z_f = 3.0;
  ShadowMapData sm;
  Hsm hsm;
  std::vector<ShadowMapData> levels;
  LightShape light;

  TowerAndPlate() {
    sm.resolution = 512;
    sm.tan_half = 1.0f;
    for (int j = 0; j < sm.resolution; ++j)
      for (int i = 0; i < sm.resolution; ++i) {
        const glm::dvec3 d = sm.sample_position(i, j, 1.0);
        double z = z_f;
        if (std::abs(d.x * 2.7) <= 0.4 && std::abs(d.y * 2.7) <= 0.4) z = 2.7;          // the plate
        if (std::abs(d.x * 0.8 - 0.5) <= 0.03 && std::abs(d.y * 0.8) <= 0.03) z = 0.8;  // the tower top
        sm.depth.push_back(float(z));
      }
    hsm = build_hsm(sm);
    levels = hsm_level_maps(sm, hsm);
    light.half_extent = {0.5, 0.5};
    light.polygon = {{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}};
  }

  Receiver floor(double x) const { return {{x, 0.0123, -z_f}, {0.0, 0.0, 1.0}, 2.0 * z_f / sm.resolution}; }
};

// A receiver at the foot of a tall occluder: the kernel's z_min (the tower
// top near the light) is far nearer than z_occ over p' (a plate just above
// the receiver), so eq. (3)'s lambda alone would loop over the whole
// conservative kernel at level 0. It stays within ASSM_LEVEL_SLACK levels of
// eq. (2)'s, so the kernel at the level used is at most 2^(1 + slack) tk.
TEST(AdaptiveVisibilityTest, KernelAtTheLevelUsedStaysBounded) {
  const TowerAndPlate s;
  const double tk = 8.0;
  int bound = 0;
  for (int k = 0; k <= 60; ++k) {
    const Receiver r = s.floor(-0.6 + 1.3 * k / 60.0);
    const AdaptiveResult a = adaptive_visibility(s.levels, s.hsm, s.light, r, {tk, 0.05, 0.0f, Integral::Weighted});
    if (a.cls != PixelClass::Penumbra) continue;
    EXPECT_LE(a.kernel / std::ldexp(1.0, int(std::floor(a.lambda))), std::exp2(1.0 + ASSM_LEVEL_SLACK) * tk * 1.0001)
        << "receiver " << k;
    if (a.z_occ > 0.0) {
      const double smooth =
          std::log2(kernel_width(1.0, a.z_occ, s.z_f, s.sm.resolution, s.sm.tan_half, false) / tk);
      bound += smooth < a.lambda - 0.5;  // eq. (3) alone would have gone finer
    }
  }
  EXPECT_GT(bound, 0);
}

// Lambda is continuous as the receiver crosses the plate's hard-shadow
// outline, where the texels over p' start to occlude it: outside, no
// occluder depth is known and lambda is the conservative kernel's; inside,
// z_occ's (held ASSM_LEVEL_SLACK levels finer, the tower being far nearer).
// Counting z_occ only once a texel occludes would step lambda by a level
// there, and the visibility with it (two levels' contours differ), which a
// moving camera shows as a pixel that pops.
TEST(AdaptiveVisibilityTest, LambdaIsContinuousAcrossAnOccludersOutline) {
  const TowerAndPlate s;
  const AdaptiveParams params{8.0, 0.05, 0.0f, Integral::Weighted};
  double lo = 1e9, hi = -1e9, largest_step = 0.0, previous = -1.0;
  int penumbra = 0;
  for (int k = 0; k <= 600; ++k) {
    const AdaptiveResult a = adaptive_visibility(s.levels, s.hsm, s.light, s.floor(0.3 + 0.7 * k / 600.0), params);
    if (a.cls != PixelClass::Penumbra) {
      previous = -1.0;
      continue;
    }
    ++penumbra;
    lo = std::min(lo, a.lambda);
    hi = std::max(hi, a.lambda);
    if (previous >= 0.0) largest_step = std::max(largest_step, std::abs(a.lambda - previous));
    previous = a.lambda;
  }
  ASSERT_GT(penumbra, 100);
  EXPECT_GT(hi - lo, 0.9);          // the receivers cross from one level to the next
  EXPECT_LT(largest_step, 0.05);    // by steps of at most 0.05 (a level's was 1)
}

// Section 5.1's z_occ over a floor that slopes away from the light: at the
// coarse level that eq. (2) selects, a texel's min depth is the floor's own
// nearest point across 2^l texels, closer to the light than p. It must not
// count as an occluder (it would put z_occ at p: eq. (4)'s penumbra near 0
// and lambda far too fine), while a plate above p still does.
TEST(AdaptiveVisibilityTest, OccluderDepthIgnoresTheReceiversOwnSlope) {
  const double z_f = 3.0, g = 0.6;  // the floor: depth = z_f + g x
  for (const bool plate : {false, true}) {
    ShadowMapData sm;
    sm.resolution = 256;
    sm.tan_half = 1.0f;
    for (int j = 0; j < sm.resolution; ++j)
      for (int i = 0; i < sm.resolution; ++i) {
        const glm::dvec3 d = sm.sample_position(i, j, 1.0);
        double z = z_f / (1.0 - g * d.x);
        if (plate && std::abs(d.x - 0.1) <= 0.2 && std::abs(d.y) <= 0.2) z = 1.0;
        sm.depth.push_back(float(z));
      }
    const Hsm hsm = build_hsm(sm);
    int tested = 0;
    for (int i = 120; i < 160; i += 6)
      for (int j = 110; j < 146; j += 5) {
        const glm::dvec3 d = sm.sample_position(i, j, 1.0);
        const double z = z_f / (1.0 - g * d.x);
        const Receiver r{d * z, glm::normalize(glm::dvec3(g, 0.0, 1.0)),
                         soft_shadow_bias(1.0, sm.tan_half, sm.resolution, z)};
        for (const double kernel : {20.0, 70.0, 130.0}) {  // levels 1, 3 and 4 with tk = 8
          const double z_occ = occluder_depth(sm, hsm, r, kernel, 8.0).z;
          if (plate)
            EXPECT_NEAR(z_occ, 1.0, 1e-6) << i << "," << j << " kernel " << kernel;
          else
            EXPECT_EQ(z_occ, 0.0) << i << "," << j << " kernel " << kernel;
          ++tested;
        }
      }
    EXPECT_GT(tested, 100);
  }
}

}  // namespace