// Section 3's classification against the walk it saves (no GL needed): a
// receiver is lit where no sample of its kernel closer than p can lie above
// its tangent plane, as the walk would find; the HSM's depths alone call it
// penumbra.
#include "core/occlusion_test.h"
#include "core/soft_visibility.h"
#include "core/visibility_terms.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace assm {
namespace {

// A ledge at depth 1.9 across the map (p is at 2) under a square light of
// half width 0.5, and a receiver at the map's centre of normal n.
struct Ledge {
  ShadowMapData sm;
  Hsm hsm;
  LightShape light;
  Receiver r;
  explicit Ledge(const glm::dvec3& n) {
    sm.resolution = 256;
    sm.tan_half = 1.0f;
    sm.depth.assign(size_t(256) * 256, 1.9f);
    hsm = build_hsm(sm);
    light.polygon = {{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}};
    light.half_extent = {0.5, 0.5};
    r.p = {0.0, 0.0, -2.0};
    r.n = glm::normalize(n);
    r.bias = soft_shadow_bias(1.0, sm.tan_half, sm.resolution, 2.0);
  }
};

TEST(ClassifyTest, AReceiverWhoseCloserSamplesAllLieBelowItsPlaneIsLit) {
  // Facing away from the light, past the terminator: the light and the
  // ledge between lie below p's tangent plane. The HSM's depths alone see
  // occluder candidates in the kernel; none occludes, and the walk over the
  // kernel finds none.
  const Ledge away({1.0, 0.0, -1.0});
  const glm::dvec2 half(0.5 * kernel_width(1.0, 1.9, 2.0, 256, 1.0));
  const glm::dvec2 c = away.sm.image_coordinates(away.r.p);
  int occluding = 0;
  for (int j = int(c.y - half.y) - 1; j <= int(c.y + half.y) + 1; ++j)
    for (int i = int(c.x - half.x) - 1; i <= int(c.x + half.x) + 1; ++i)
      occluding += away.r.occluded_by(away.sm, i, j) ? 1 : 0;
  ASSERT_EQ(occluding, 0);
  const SsmResult k = classify(away.sm, away.hsm, away.light, away.r);
  EXPECT_EQ(k.cls, PixelClass::Lit);
  for (Integral integral : {Integral::Area, Integral::Weighted}) {
    EXPECT_EQ(contour_visibility(away.sm, away.light, away.r, half, 0.0f, integral),
              ssm_visibility(away.sm, away.hsm, away.light, away.r, 0.0f, integral).visibility);
  }

  // Facing the light, the same ledge is an occluder: umbra.
  const Ledge facing({0.3, 0.0, 1.0});
  EXPECT_EQ(classify(facing.sm, facing.hsm, facing.light, facing.r).cls, PixelClass::Umbra);
  // Tilted so that the light straddles p's horizon: the ledge's part on the
  // side p faces occludes, and p is in penumbra.
  const Ledge grazing({1.0, 0.0, 0.1});
  const SsmResult g = classify(grazing.sm, grazing.hsm, grazing.light, grazing.r);
  EXPECT_EQ(g.cls, PixelClass::Penumbra);
  EXPECT_LT(ssm_visibility(grazing.sm, grazing.hsm, grazing.light, grazing.r, 0.0f, Integral::Area).visibility, 0.99);
}

// The plane tests over a box of texels and depths read the two corners
// their slopes pick at each depth; rounding is monotonic, so they decide as
// all eight corners do, to the bit (random receivers, facets and boxes, on
// both kinds of map).
TEST(ClassifyTest, TheBoxTestsDecideAsTheirEightCornersDo) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int above = 0, below = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    ShadowMapData sm;
    sm.resolution = 64;
    sm.tan_half = 0.8f;
    sm.orthographic = trial % 2 == 1;
    Receiver r;
    r.p = {u(rng), u(rng), -2.0 - u(rng)};
    r.n = glm::normalize(glm::dvec3(u(rng), u(rng), u(rng)));
    if (trial % 3 == 0) r.facet = glm::normalize(r.n + 0.3 * glm::dvec3(u(rng), u(rng), u(rng)));
    r.bias = 0.01 * (1.0 + u(rng));
    const detail::OcclusionTest t(sm, r);
    const glm::ivec2 lo(int(32 + 31 * u(rng)), int(32 + 31 * u(rng)));
    const glm::ivec2 hi = lo + glm::ivec2(int(8 + 8 * u(rng)), int(8 + 8 * u(rng)));
    const double z_lo = 1.0 + std::abs(u(rng)), z_hi = z_lo + 0.5 * std::abs(u(rng));
    bool all_above = true, tangent_below = true, facet_below = r.has_facet();
    const Receiver tangent_only = [&] { Receiver q = r; q.facet = glm::dvec3(0.0); return q; }();
    const detail::OcclusionTest tangent(sm, tangent_only);
    const Receiver facet_only = [&] { Receiver q = r; q.n = r.has_facet() ? r.facet : r.n; q.facet = glm::dvec3(0.0); return q; }();
    const detail::OcclusionTest facet(sm, facet_only);
    for (int k = 0; k < 8; ++k) {
      const int i = (k & 1) ? hi.x : lo.x, j = (k & 2) ? hi.y : lo.y;
      const double z = (k & 4) ? z_hi : z_lo;
      all_above = all_above && t.above(i, j, z);
      tangent_below = tangent_below && !tangent.above(i, j, z);
      facet_below = facet_below && !facet.above(i, j, z);
    }
    EXPECT_EQ(t.box_above(lo, hi, z_lo, z_hi), all_above) << trial;
    EXPECT_EQ(t.box_below(lo, hi, z_lo, z_hi), tangent_below || facet_below) << trial;
    above += all_above;
    below += tangent_below || facet_below;
  }
  EXPECT_GT(above, 1000);  // both outcomes are common
  EXPECT_GT(below, 1000);
}

// The HSM level of a kernel width (eq. 2's floor(log2 w)) and the scale
// from level-0 texels to that level's, as level_bounds reads them: exact.
TEST(ClassifyTest, KernelLevelsAndTheirTexelScalesAreExact) {
  for (int l = 0; l < 40; ++l) {
    EXPECT_EQ(detail::inverse_power_of_two(l), std::ldexp(1.0, -l));
    EXPECT_EQ(detail::kernel_level(std::ldexp(1.0, l), 64), l);
    EXPECT_EQ(detail::kernel_level(std::nextafter(std::ldexp(1.0, l + 1), 0.0), 64), l);
  }
  EXPECT_EQ(detail::kernel_level(0.3, 11), 0);
  EXPECT_EQ(detail::kernel_level(1e30, 11), 11);
  EXPECT_EQ(detail::kernel_level(std::numeric_limits<double>::quiet_NaN(), 11), 0);
}

}  // namespace
}  // namespace assm
