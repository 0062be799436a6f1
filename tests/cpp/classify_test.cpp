// Section 3's classification against the walk it saves (no GL needed): a
// receiver is lit where no sample of its kernel closer than p can lie above
// its tangent plane, as the walk would find; the HSM's depths alone call it
// penumbra.
#include "core/occlusion_test.h"
#include "core/soft_visibility.h"
#include "core/visibility_terms.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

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

// classify() started from a KernelGroup's z_start ends as it does from the
// map's minimum, to the bit, for every receiver of the group: random maps of
// occluders (both kinds), groups of neighbouring receivers with random
// normals and kernel scales, a NaN one and one behind the light among them.
TEST(ClassifyTest, AGroupStartRefinesEachReceiverToItsOwnEnd) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int raised = 0, penumbra = 0, lit = 0, umbra = 0, groups = 0;
  for (int map = 0; map < 8; ++map) {
    ShadowMapData sm;
    sm.resolution = 256;
    sm.tan_half = 0.7f;
    sm.orthographic = map % 2 == 1;
    sm.depth.assign(size_t(256) * 256, 3.0f);
    for (int box = 0; box < 40; ++box) {  // occluders of random sizes and depths
      const int x0 = int(u(rng) * 240), y0 = int(u(rng) * 240), w = 1 + int(u(rng) * 40), h = 1 + int(u(rng) * 40);
      const float z = float(1.0 + 1.7 * u(rng));
      for (int y = y0; y < std::min(y0 + h, 256); ++y)
        for (int x = x0; x < std::min(x0 + w, 256); ++x) sm.depth[size_t(y) * 256 + size_t(x)] = z;
    }
    const Hsm hsm = build_hsm(sm);
    LightShape light;
    const double lw = 0.3 * u(rng) * u(rng);
    light.polygon = {{-lw, -lw}, {lw, -lw}, {lw, lw}, {-lw, lw}};
    light.half_extent = {lw, lw};
    const double z_map = hsm.at(hsm.top(), 0, 0).x;
    for (int g = 0; g < 400; ++g, ++groups) {
      // 16 receivers in a patch of random size around a random point.
      const double spread = 0.3 * u(rng) * u(rng);
      const glm::dvec3 at(2.0 * u(rng) - 1.0, 2.0 * u(rng) - 1.0, -2.95);
      std::vector<Receiver> group(16);
      for (Receiver& r : group) {
        r.p = at + spread * glm::dvec3(u(rng) - 0.5, u(rng) - 0.5, 0.2 * (u(rng) - 0.5));
        if (!sm.orthographic) r.p.x *= -r.p.z * sm.tan_half, r.p.y *= -r.p.z * sm.tan_half;
        else r.p.x *= sm.tan_half, r.p.y *= sm.tan_half;
        r.n = glm::normalize(glm::dvec3(u(rng) - 0.5, u(rng) - 0.5, 1.0));
        r.bias = soft_shadow_bias(1.0, sm.tan_half, sm.resolution, -r.p.z);
        r.kernel_scale = 1.0 + 0.5 * u(rng);
      }
      if (g % 50 == 0) group[3].p.x = std::numeric_limits<double>::quiet_NaN();
      KernelGroup kernels(sm, light);
      for (const Receiver& r : group) kernels.add(r);
      if (g % 50 == 1) {  // behind the light: the caller never adds one, and none may harm the others
        Receiver behind = group[0];
        behind.p.z = 0.5;
        kernels.add(behind);
      }
      const double start = kernels.start(hsm);
      ASSERT_GE(start, z_map);
      raised += start > z_map;
      for (const Receiver& r : group) {
        const SsmResult own = classify(sm, hsm, light, r), from = classify(sm, hsm, light, r, start);
        ASSERT_EQ(int(from.cls), int(own.cls)) << map << " " << g;
        penumbra += own.cls == PixelClass::Penumbra;
        lit += own.cls == PixelClass::Lit;
        umbra += own.cls == PixelClass::Umbra;
        if (own.cls == PixelClass::Lit) continue;  // its kernel is the last step's, which the start may skip
        ASSERT_EQ(from.kernel_half, own.kernel_half) << map << " " << g;
        ASSERT_EQ(from.level, own.level) << map << " " << g;
        // The start is at or below the receiver's own end: its kernel there
        // holds the receiver's own.
        const glm::dvec2 wide = detail::KernelSizer(sm, light, r).half(start);
        EXPECT_GE(wide.x, own.kernel_half.x);
        EXPECT_GE(wide.y, own.kernel_half.y);
      }
    }
  }
  // All outcomes occur, and most starts are above the map's minimum.
  EXPECT_GT(penumbra, 5000);
  EXPECT_GT(lit, 5000);
  EXPECT_GT(umbra, 500);
  EXPECT_GT(raised, groups / 2);
}

}  // namespace
}  // namespace assm
