// The walk's band cull (core/light_wedges.h) against the back-projection
// itself: every point of a box it culls lifts outside the light, for area,
// sphere and sun planes; and it culls often enough to matter. Its column
// cull against the box cull of each column.
#include "core/light_wedges.h"
#include "core/visibility_terms.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace assm {
namespace {

bool lifts_outside(const LightShape& light, const glm::dvec2& q) {
  if (light.round()) return glm::dot(q / light.round_axes, q / light.round_axes) > 1.0;
  const size_t n = light.polygon.size();
  for (size_t k = 0; k < n; ++k) {
    const glm::dvec2 a = light.polygon[k], e = light.polygon[(k + 1) % n] - a;
    if (e.x * (q.y - a.y) - e.y * (q.x - a.x) < 0.0) return true;
  }
  return false;
}

struct Case {
  const char* name;
  int plane;
  bool ortho;
  LightShape light;
};

// An area square, a sphere light's disk and the sun.
std::vector<Case> light_cases() {
  LightShape square{{{-0.4, -0.3}, {0.4, -0.3}, {0.4, 0.3}, {-0.4, 0.3}}, {0.4, 0.3}};
  LightShape disk = square;
  disk.round_axes = {0.25, 0.25};
  disk.half_extent = {0.25, 0.25};
  disk.plane = ASSM_PLANE_SPHERE;
  LightShape sun{{{-0.02, -0.02}, {0.02, -0.02}, {0.02, 0.02}, {-0.02, 0.02}}, {0.02, 0.02}};
  sun.plane = ASSM_PLANE_SUN;
  return {{"area", ASSM_PLANE_AREA, false, square},
          {"sphere", ASSM_PLANE_SPHERE, false, disk},
          {"sun", ASSM_PLANE_SUN, true, sun}};
}

ShadowMapData map_for(const Case& c) {
  ShadowMapData sm;
  sm.resolution = 512;
  sm.tan_half = c.ortho ? 4.0f : 1.0f;
  sm.orthographic = c.ortho;
  return sm;
}

// A receiver in the map's view, tilted: its depth zp and NDC.
Receiver random_receiver(const Case& c, const ShadowMapData& sm, std::mt19937& rng, double& zp, glm::dvec2& ndc) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  zp = 2.0 + 6.0 * u01(rng);
  ndc = {0.8 * (2.0 * u01(rng) - 1.0), 0.8 * (2.0 * u01(rng) - 1.0)};
  const double s = (c.ortho ? 1.0 : zp) * sm.tan_half;
  Receiver r{{ndc.x * s, ndc.y * s, -zp}, glm::normalize(glm::dvec3(u01(rng) - 0.5, u01(rng) - 0.5, 1.0)), 0.0};
  r.set_light_plane(c.plane);
  return r;
}

TEST(LightWedgesTest, EveryPointOfACulledBoxLiftsOutsideTheLight) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  for (const Case& c : light_cases()) {
    const ShadowMapData sm = map_for(c);
    int culled = 0, boxes = 0;
    for (int trial = 0; trial < 4000; ++trial) {
      double zp;
      glm::dvec2 ndc;
      const Receiver r = random_receiver(c, sm, rng, zp, ndc);
      const LightWedges wedges(sm, c.light, r);
      // A box of samples near p' at occluder depths.
      const double w = 0.2 * u01(rng), h = 0.2 * u01(rng);
      const double x0 = ndc.x + 0.3 * (2.0 * u01(rng) - 1.0), y0 = ndc.y + 0.3 * (2.0 * u01(rng) - 1.0);
      const double z1 = zp * (0.2 + 0.79 * u01(rng)), z0 = z1 * (0.5 + 0.5 * u01(rng));
      ++boxes;
      if (!wedges.box_misses_light(x0, x0 + w, y0, y0 + h, z0, z1)) continue;
      ++culled;
      const glm::dvec3 p_plane = r.to_plane(r.p);
      for (int k = 0; k < 64; ++k) {
        const double x = x0 + w * u01(rng), y = y0 + h * u01(rng), z = z0 + (z1 - z0) * u01(rng);
        const double sz = (c.ortho ? 1.0 : z) * sm.tan_half;
        const glm::dvec2 q = detail::back_project(r, p_plane, {x * sz, y * sz, -z});
        ASSERT_TRUE(lifts_outside(c.light, q)) << c.name << " trial " << trial << " lifts to " << q.x << ", " << q.y;
      }
    }
    // Not vacuous: boxes of the kind a kernel's bands are get culled.
    EXPECT_GT(culled, boxes / 10) << c.name;
    EXPECT_LT(culled, boxes) << c.name;
  }
}

// columns_missing_light culls a column only where box_misses_light culls
// it, and (but for the margin) every such column: the walk drops those
// columns' blocks, whose edges the box cull has shown miss the light.
TEST(LightWedgesTest, TheColumnCullIsTheBoxCullOfEachColumn) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  for (const Case& c : light_cases()) {
    const ShadowMapData sm = map_for(c);
    int culled = 0, columns = 0, box_culled = 0;
    for (int trial = 0; trial < 2000; ++trial) {
      double zp;
      glm::dvec2 ndc;
      const Receiver r = random_receiver(c, sm, rng, zp, ndc);
      const LightWedges wedges(sm, c.light, r);
      // A band of n columns of width dx near p', at occluder depths.
      const int n = 1 + int(63.0 * u01(rng));
      const double dx = 0.6 * u01(rng) / n, h = 0.05 * u01(rng);
      const double x0 = ndc.x + 0.3 * (2.0 * u01(rng) - 1.0) - 0.5 * n * dx, y0 = ndc.y + 0.3 * (2.0 * u01(rng) - 1.0);
      const double z1 = zp * (0.2 + 0.79 * u01(rng)), z0 = z1 * (0.5 + 0.5 * u01(rng));
      const std::uint64_t cull = wedges.columns_missing_light(x0, dx, n, y0, y0 + h, z0, z1);
      ASSERT_EQ(cull >> n, 0u) << c.name << " trial " << trial;  // only the band's columns
      for (int b = 0; b < n; ++b) {
        const bool box = wedges.box_misses_light(x0 + b * dx, x0 + (b + 1) * dx, y0, y0 + h, z0, z1);
        const bool column = (cull >> b & 1u) != 0u;
        ++columns;
        box_culled += box;
        culled += column;
        ASSERT_TRUE(box || !column) << c.name << " trial " << trial << " column " << b << " of " << n;
      }
    }
    // Not vacuous, and all but the margin's columns.
    EXPECT_GT(culled, columns / 10) << c.name;
    EXPECT_GE(culled, box_culled - box_culled / 100) << c.name;
    // A receiver off the numbers (NaN) culls nothing, as the box test.
    Receiver nan_r{{std::nan(""), 0.0, -3.0}, {0.0, 0.0, 1.0}, 0.0};
    nan_r.set_light_plane(c.plane);
    const LightWedges nan_wedges(sm, c.light, nan_r);
    EXPECT_EQ(nan_wedges.columns_missing_light(-0.5, 0.01, 64, -0.1, 0.1, 1.0, 2.0), 0u) << c.name;
  }
}

}  // namespace
}  // namespace assm
