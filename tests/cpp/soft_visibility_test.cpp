// CPU reference of sections 3 and 4 on a synthetic shadow map whose answer is
// known in closed form (no GL needed).
#include "core/soft_visibility.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace {

using namespace assm;

TEST(SoftVisibilityTest, KernelSizeOfEquationOne) {
  // w_l = 1, r = 1024, tan = 1 (w_n = 2 z_n): 1 * 1024 / 2 * (1/1 - 1/2) = 256.
  EXPECT_DOUBLE_EQ(kernel_width(1.0, 1.0, 2.0, 1024, 1.0), 256.0);
  EXPECT_DOUBLE_EQ(kernel_width(0.5, 2.0, 4.0, 512, 0.5), 0.5 * 512 / 1.0 * (0.5 - 0.25));
  EXPECT_DOUBLE_EQ(kernel_width(1.0, 3.0, 3.0, 512, 1.0), 0.0);  // occluder at the receiver
}

TEST(SoftVisibilityTest, HsmMatchesBruteForceMinMax) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<float> U(0.5f, 9.0f);
  ShadowMapData sm;
  sm.resolution = 37;  // not a power of two: the last texel of a level covers fewer
  for (int k = 0; k < 37 * 37; ++k)
    sm.depth.push_back(k % 11 == 0 ? std::numeric_limits<float>::infinity() : U(rng));
  const Hsm h = build_hsm(sm);
  ASSERT_EQ(h.size.back(), 1);
  for (int l = 0; l <= h.top(); ++l)
    for (int j = 0; j < h.size[size_t(l)]; ++j)
      for (int i = 0; i < h.size[size_t(l)]; ++i) {
        float lo = std::numeric_limits<float>::infinity(), hi = -lo;
        const int s = 1 << l;
        for (int y = j * s; y < std::min((j + 1) * s, 37); ++y)
          for (int x = i * s; x < std::min((i + 1) * s, 37); ++x) {
            lo = std::min(lo, sm.at(x, y));
            hi = std::max(hi, sm.at(x, y));
          }
        EXPECT_EQ(h.at(l, i, j).x, lo);
        EXPECT_EQ(h.at(l, i, j).y, hi);
      }
}

// The CPU backend's HSM reads level 0 from the map's own depths
// (Hsm::map_depth, level[0] left empty): every level, and every texel read
// through at(), is build_hsm's to the bit, odd sizes included.
TEST(SoftVisibilityTest, HsmOverTheMapsOwnDepthsMatchesTheCopiedOne) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> U(0.5f, 9.0f);
  for (const int r : {37, 64}) {
    ShadowMapData sm;
    sm.resolution = r;
    for (int k = 0; k < r * r; ++k) sm.depth.push_back(k % 13 == 0 ? std::numeric_limits<float>::infinity() : U(rng));
    const Hsm copied = build_hsm(sm);
    Hsm direct = allocate_hsm(sm);
    direct.level[0].clear();
    direct.map_depth = sm.depth.data();
    for (int l = 1; l <= direct.top(); ++l) reduce_hsm_rows(direct, l, 0, direct.size[size_t(l)]);
    for (int l = 0; l <= copied.top(); ++l) {
      if (l > 0) {
        EXPECT_EQ(direct.level[size_t(l)], copied.level[size_t(l)]) << r << " level " << l;
      }
      for (int j = -1; j <= copied.size[size_t(l)]; ++j) {
        for (int i = -1; i <= copied.size[size_t(l)]; ++i) {
          ASSERT_EQ(direct.at(l, i, j), copied.at(l, i, j)) << r << " level " << l;
        }
      }
    }
  }
}

// A square occluder (lateral half-size s around oc) whose depth is
// z_o + g (x - oc.x), over a floor at depth z_f, seen through a frustum of
// tan 1 at resolution r.
struct Synthetic {
  ShadowMapData sm;
  Hsm hsm;
  LightShape light;
  double s = 0.4, z_o = 1.0, z_f = 3.0, g = 0.0;
  glm::dvec2 oc{0.1, -0.05};
  double depth_at(double x) const { return z_o + g * (x - oc.x); }
  Synthetic(int r, double light_half, double gradient = 0.0) : g(gradient) {
    sm.resolution = r;
    sm.tan_half = 1.0f;
    for (int j = 0; j < r; ++j)
      for (int i = 0; i < r; ++i) {
        const glm::dvec3 d = sm.sample_position(i, j, 1.0);  // the ray is d z
        const double z = (z_o - g * oc.x) / (1.0 - g * d.x);
        const glm::dvec2 at_o = glm::dvec2(d) * z;
        const bool hit = std::abs(at_o.x - oc.x) <= s && std::abs(at_o.y - oc.y) <= s;
        sm.depth.push_back(float(hit ? z : z_f));
      }
    hsm = build_hsm(sm);
    light.half_extent = {light_half, light_half};
    light.polygon = {{-light_half, -light_half}, {light_half, -light_half}, {light_half, light_half}, {-light_half, light_half}};
  }
  Receiver receiver(glm::dvec2 xy) const {
    const double texel = 2.0 * sm.tan_half * z_f / sm.resolution;
    return {{xy.x, xy.y, -z_f}, {0.0, 0.0, 1.0}, texel};
  }
  // Exact visibility: the occluder back-projected from p, clipped to the light.
  double exact(const Receiver& r, Integral integral) const {
    const LightPlaneMeasure m{integral, r.p, r.n};
    std::vector<glm::dvec2> q;
    for (glm::dvec2 c : {glm::dvec2(-1, -1), glm::dvec2(1, -1), glm::dvec2(1, 1), glm::dvec2(-1, 1)}) {
      const glm::dvec2 x = oc + s * c;
      const double k = z_f / (z_f - depth_at(x.x));
      q.push_back(glm::dvec2(r.p) + (x - glm::dvec2(r.p)) * k);
    }
    return 1.0 - m(clip_to_convex(q, light.polygon)) / m(light.polygon);
  }
};

TEST(SoftVisibilityTest, SsmMatchesTheExactPenumbraOfAPlanarOccluder) {
  const Synthetic syn(512, 0.5, 0.25);
  int penumbra = 0;
  double bias_sum = 0.0;
  for (int k = 0; k < 41; ++k) {  // a line across the shadow, lit to umbra to lit
    // Off the grid of texel borders, so no receiver sits exactly on a contour.
    const Receiver r = syn.receiver({-1.5123 + 3.0 * k / 40.0, 0.1});
    for (Integral integral : {Integral::Area, Integral::Weighted}) {
      const SsmResult res = ssm_visibility(syn.sm, syn.hsm, syn.light, r, 0.0f, integral);
      const double e = syn.exact(r, integral);
      EXPECT_NEAR(res.visibility, e, 0.01) << "x " << r.p.x;
      if (res.cls == PixelClass::Penumbra) {
        ++penumbra;
        bias_sum += res.visibility - e;
      }
      if (e == 1.0) { EXPECT_NE(res.cls, PixelClass::Umbra); }
      if (e == 0.0) { EXPECT_NE(res.cls, PixelClass::Lit); }
    }
  }
  EXPECT_GT(penumbra, 10);
  EXPECT_NEAR(bias_sum / penumbra, 0.0, 0.003);  // no systematic over- or underestimation
}

// A receiver on a facet of a smooth-shaded mesh: light below the facet's
// plane reaches the facet's back, so it is not visible, while the shading
// normal's cosine weighs what is. Brute force over the light (a fine grid,
// occluder tested per ray) against SSM, GBP06 and the unoccluded share, for
// a square and a disk light, with the facet's plane cutting the light.
TEST(SoftVisibilityTest, TheLightBehindTheFacetsPlaneIsNotVisible) {
  for (const bool disk : {false, true}) {
    Synthetic syn(512, 0.5, 0.0);
    if (disk) syn.light.round_axes = {0.5, 0.5};
    const auto brute = [&](const Receiver& r, bool with_facet) {
      constexpr int kGrid = 500;
      double seen = 0.0, all = 0.0;
      const double t = (syn.z_f - syn.z_o) / syn.z_f;  // where a ray crosses the occluder's depth
      for (int b = 0; b < kGrid; ++b)
        for (int a = 0; a < kGrid; ++a) {
          const glm::dvec3 l{-0.5 + (a + 0.5) / kGrid, -0.5 + (b + 0.5) / kGrid, 0.0};
          if (disk && l.x * l.x + l.y * l.y > 0.25) continue;
          const glm::dvec3 d = l - r.p;
          const double w = std::max(glm::dot(r.n, d), 0.0) * d.z / std::pow(glm::dot(d, d), 2.0);
          all += w;
          const glm::dvec3 x = r.p + d * t;
          const bool hit = std::abs(x.x - syn.oc.x) <= syn.s && std::abs(x.y - syn.oc.y) <= syn.s;
          if (!hit && (!with_facet || glm::dot(r.facet, d) > 0.0)) seen += w;
        }
      return seen / all;
    };
    int clipped = 0, shadowed = 0;
    for (int k = 0; k <= 30; ++k) {
      Receiver r = syn.receiver({-1.2123 + 2.6 * k / 30.0, 0.1});
      r.n = glm::normalize(glm::dvec3(0.15, 0.0, 1.0));
      r.facet = glm::normalize(glm::dvec3(1.0, 0.0, 0.1));  // its plane crosses the light at x = p.x - 0.3
      const double e = brute(r, true), unclipped = brute(r, false);
      clipped += unclipped - e > 0.05;
      const SsmResult ssm = ssm_visibility(syn.sm, syn.hsm, syn.light, r, 0.0f, Integral::Weighted);
      const double gbp = gbp06_visibility(syn.sm, syn.hsm, syn.light, r, Integral::Weighted);
      if (ssm.cls == PixelClass::Lit) {
        EXPECT_NEAR(ssm.visibility, e, 3e-3) << "x " << r.p.x << (disk ? " disk" : " square");
        EXPECT_NEAR(facet_visibility(syn.light, r, Integral::Weighted), e, 3e-3);
      } else {
        // The facet's plane cuts the occluder here: the samples below it
        // are left out (Receiver::occluded_by), and the contour along the
        // cut, within half a texel of it, lands beside the clipped light's
        // edge instead of on it (up to 0.025 of the light).
        shadowed += unclipped - e > 0.05;
        EXPECT_NEAR(ssm.visibility, e, 0.03) << "x " << r.p.x << (disk ? " disk" : " square");
        EXPECT_NEAR(gbp, e, 0.03) << "x " << r.p.x << (disk ? " disk" : " square");
      }
      // Without a facet (the shading normal's own plane) nothing changes.
      r.facet = glm::dvec3(0.0);
      EXPECT_NEAR(ssm_visibility(syn.sm, syn.hsm, syn.light, r, 0.0f, Integral::Weighted).visibility, unclipped,
                  ssm.cls == PixelClass::Lit ? 3e-3 : 0.01);
    }
    EXPECT_GE(clipped, 6) << clipped;
    EXPECT_GE(shadowed, 3) << shadowed;  // receivers both shadowed and clipped
  }
}

TEST(SoftVisibilityTest, LightCentreTestFollowsTheContourNotTheNearestSample) {
  // Receivers just inside and outside the hard shadow border from the centre.
  const Synthetic syn(64, 0.05);
  const double border = (syn.oc.x + syn.s) * syn.z_f / syn.z_o;  // x of the hard-shadow edge
  const auto v = [&](double x) {
    return ssm_visibility(syn.sm, syn.hsm, syn.light, syn.receiver({x, 0.0}), 0.0f, Integral::Area).visibility;
  };
  EXPECT_LT(v(border - 0.08), 0.5);
  EXPECT_GT(v(border + 0.08), 0.5);
}

TEST(SoftVisibilityTest, Gbp06OverestimatesAndPcssIsPlausible) {
  const Synthetic syn(256, 0.5, 0.4);
  double ssm_err = 0.0, gbp_err = 0.0, gbp_bias = 0.0, pcss_err = 0.0;
  int n = 0;
  for (int k = 0; k < 41; ++k) {
    const Receiver r = syn.receiver({-1.5123 + 3.0 * k / 40.0, 0.3});
    const double e = syn.exact(r, Integral::Area);
    if (e <= 0.0 || e >= 1.0) continue;
    ssm_err += std::abs(ssm_visibility(syn.sm, syn.hsm, syn.light, r, 0.0f, Integral::Area).visibility - e);
    const double g = gbp06_visibility(syn.sm, syn.hsm, syn.light, r, Integral::Area);
    gbp_err += std::abs(g - e);
    gbp_bias += g - e;
    pcss_err += std::abs(pcss_visibility(syn.sm, syn.hsm, syn.light, r) - e);
    ++n;
  }
  ASSERT_GT(n, 10);
  EXPECT_LT(gbp_bias / n, -0.005);  // GBP06's overlaps darken the penumbra
  EXPECT_LT(ssm_err, gbp_err);
  EXPECT_LT(ssm_err, pcss_err);
  EXPECT_LT(pcss_err / n, 0.15);
}

TEST(SoftVisibilityTest, TiltedReceiverDoesNotShadowItself) {
  // A floor tilted 60 degrees from the light direction, nothing above it.
  ShadowMapData sm;
  sm.resolution = 128;
  const glm::dvec3 n = glm::normalize(glm::dvec3(std::sin(1.0472), 0.0, std::cos(1.0472)));
  const glm::dvec3 o(0.0, 0.0, -3.0);  // a point of the plane
  for (int j = 0; j < 128; ++j)
    for (int i = 0; i < 128; ++i) {
      const glm::dvec3 d = sm.sample_position(i, j, 1.0);
      sm.depth.push_back(float(glm::dot(n, o) / glm::dot(n, d)));  // ray (d z) on the plane
    }
  const Hsm h = build_hsm(sm);
  LightShape light{{{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}}, {0.5, 0.5}};
  const Receiver r{o, n, 2.0 * 3.0 / 128};
  EXPECT_EQ(ssm_visibility(sm, h, light, r, 0.0f, Integral::Weighted).visibility, 1.0);
  EXPECT_EQ(gbp06_visibility(sm, h, light, r, Integral::Weighted), 1.0);
  EXPECT_EQ(pcss_visibility(sm, h, light, r), 1.0);
}

// A floor sloped away from the light and, from texel column 128 on, an
// overhang 0.6 above it. Receivers on the floor under the overhang's edge
// have kernels that hold the overhang (occluding) and, towards the light,
// the floor (closer than p, but on its tangent plane): the light is seen
// past the edge until the kernel clears it. Umbra must then mean what the
// walk would give, 0, and the visibility must not step to 0 from there.
TEST(SoftVisibilityTest, UmbraOnlyWhereEveryKernelSampleOccludes) {
  ShadowMapData sm;
  sm.resolution = 256;
  const glm::dvec3 n = glm::normalize(glm::dvec3(std::sin(0.7), 0.0, std::cos(0.7)));
  const glm::dvec3 o(0.0, 0.0, -3.0);
  const auto floor_at = [&](glm::dvec2 uv) {  // the floor's point seen through texel coordinates uv
    const glm::dvec3 d(uv.x / 128.0 - 1.0, uv.y / 128.0 - 1.0, -1.0);
    return d * (glm::dot(n, o) / glm::dot(n, d));
  };
  for (int j = 0; j < 256; ++j)
    for (int i = 0; i < 256; ++i)
      sm.depth.push_back(float(-floor_at({i + 0.5, j + 0.5}).z - (i >= 128 ? 0.6 : 0.0)));
  const Hsm hsm = build_hsm(sm);
  const LightShape light{{{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}}, {0.5, 0.5}};
  int umbra = 0, seen_past_the_edge = 0;
  double last = -1.0;
  for (int k = 0; k <= 120; ++k) {  // from 2 texels before the edge to 22 past it
    const glm::dvec3 p = floor_at({126.0 + k * 0.2 + 0.013, 100.3});
    const Receiver r{p, n, 2.0 * -p.z / 256.0};
    const SsmResult c = classify(sm, hsm, light, r);
    const double v = contour_visibility(sm, light, r, c.kernel_half, 0.0f, Integral::Weighted, nullptr, &hsm, 0);
    if (c.cls == PixelClass::Umbra) {
      ++umbra;
      EXPECT_EQ(v, 0.0) << "texel " << 126.0 + k * 0.2;
    } else if (c.cls == PixelClass::Penumbra && k > 15 && v > 0.0) {
      ++seen_past_the_edge;
    }
    const double shown = c.cls == PixelClass::Penumbra ? v : c.cls == PixelClass::Umbra ? 0.0 : 1.0;
    if (last >= 0.0) { EXPECT_LT(std::abs(shown - last), 0.05) << "texel " << 126.0 + k * 0.2; }
    last = shown;
  }
  EXPECT_GT(umbra, 10);              // the kernel clears the edge
  EXPECT_GT(seen_past_the_edge, 5);  // and before that the light is seen past it
}

// A convex ridge of two facets, nothing above it, and receivers on the
// steep facet rising towards the ridge (63 degrees from the light's axis)
// with the smooth (vertex-averaged) normal of a low-poly mesh. Between p
// and the ridge the facet is closer to the light than p and above the
// smooth normal's tangent plane, but on the facet's own plane: it hides
// nothing p's facet sees, so every method gives the unshadowed value.
// Without the facet's plane test the facet shadowed itself: its contour
// lies texels from p, and the back-projection magnifies its half-texel
// steps across the light.
TEST(SoftVisibilityTest, AReceiversOwnFacetDoesNotShadowIt) {
  ShadowMapData sm;
  sm.resolution = 256;
  const glm::dvec3 na = glm::normalize(glm::dvec3(-2.0, 0.0, 1.0)), nb = glm::normalize(glm::dvec3(0.6, 0.0, 1.0));
  const glm::dvec3 ridge(0.3, 0.0, -3.0);
  const auto on_facet = [&](const glm::dvec3& n, const glm::dvec3& d) { return d * (glm::dot(n, ridge) / glm::dot(n, d)); };
  for (int j = 0; j < 256; ++j)
    for (int i = 0; i < 256; ++i) {
      const glm::dvec3 d = sm.sample_position(i, j, 1.0);
      // The farther of the two planes from the light: a roof, convex.
      sm.depth.push_back(float(std::max(-on_facet(na, d).z, -on_facet(nb, d).z)));
    }
  const Hsm hsm = build_hsm(sm);
  const std::vector<ShadowMapData> levels = hsm_level_maps(sm, hsm);
  const LightShape light{{{-1.5, -1.5}, {1.5, -1.5}, {1.5, 1.5}, {-1.5, 1.5}}, {1.5, 1.5}};
  AdaptiveParams params;
  params.tk = 8.0;  // coarse levels too
  double worst_without = 1.0;
  for (double dx = 0.05; dx <= 0.5; dx += 0.05) {
    const glm::dvec3 p = on_facet(na, glm::normalize(glm::dvec3(ridge.x - dx, 0.01, -3.0)));
    Receiver r{p, glm::normalize(na + nb), 2.0 * -p.z / 256.0};
    r.facet = na;
    const double lit = facet_visibility(light, r, Integral::Weighted);
    EXPECT_NEAR(ssm_visibility(sm, hsm, light, r, 0.0f, Integral::Weighted).visibility, lit, 1e-6) << dx;
    EXPECT_NEAR(adaptive_visibility(levels, hsm, light, r, params).visibility, lit, 1e-6) << dx;
    EXPECT_NEAR(gbp06_visibility(sm, hsm, light, r, Integral::Weighted), lit, 1e-6) << dx;
    r.facet = glm::dvec3(0.0);  // the smooth normal's plane alone
    worst_without = std::min(worst_without, ssm_visibility(sm, hsm, light, r, 0.0f, Integral::Weighted).visibility);
  }
  EXPECT_LT(worst_without, 0.9);  // the facet then shadows itself
}

TEST(SoftVisibilityTest, AnOccluderAtTheLightKeepsTheKernelWithinTheMap) {
  // One sample almost at the light: eq. (1)'s kernel is billions of texels
  // wide. Classification, the contour walk and the baselines must still
  // read only the map (a walk of the whole kernel would never end), and
  // give what they give on a kernel of the map's own size.
  Synthetic syn(256, 0.5);
  syn.sm.depth[size_t(40) * 256 + 200] = 1e-7f;
  syn.hsm = build_hsm(syn.sm);
  const Receiver r = syn.receiver({0.6, 0.6});
  const SsmResult k = classify(syn.sm, syn.hsm, syn.light, r);
  ASSERT_EQ(k.cls, PixelClass::Penumbra);
  EXPECT_EQ(k.level, syn.hsm.top());
  EXPECT_GT(k.kernel_half.x, 1e8);
  const SsmResult ssm = ssm_visibility(syn.sm, syn.hsm, syn.light, r, 0.0f, Integral::Weighted);
  // The same walk over a kernel just wider than the map.
  const double whole_map = contour_visibility(syn.sm, syn.light, r, glm::dvec2(600.0), 0.0f, Integral::Weighted);
  EXPECT_EQ(ssm.visibility, whole_map);
  EXPECT_GE(ssm.visibility, 0.0);
  EXPECT_LE(ssm.visibility, 1.0);
  const double gbp = gbp06_visibility(syn.sm, syn.light, r, Integral::Weighted, k);
  SsmResult map_sized = k;
  map_sized.kernel_half = glm::dvec2(600.0);
  EXPECT_EQ(gbp, gbp06_visibility(syn.sm, syn.light, r, Integral::Weighted, map_sized));
  const double pcss = pcss_visibility(syn.sm, syn.hsm, syn.light, r);
  EXPECT_GE(pcss, 0.0);
  EXPECT_LE(pcss, 1.0);
}

}  // namespace

namespace {

// Section 5.1 on the CPU (the GPU twin is light_levels.glsl).
TEST(AdaptiveVisibilityTest, FinestLevelIsSsm) {
  const Synthetic syn(256, 0.5, 0.25);
  const auto levels = hsm_level_maps(syn.sm, syn.hsm);
  for (int k = 0; k < 21; ++k) {
    const Receiver r = syn.receiver({-1.5123 + 3.0 * k / 20.0, 0.1});
    const double ssm = ssm_visibility(syn.sm, syn.hsm, syn.light, r, 0.0f, Integral::Weighted).visibility;
    // A threshold above any kernel keeps every receiver at level 0.
    const AdaptiveResult a = adaptive_visibility(levels, syn.hsm, syn.light, r, {1e6, 0.05, 0.0f, Integral::Weighted});
    EXPECT_EQ(a.lambda, 0.0);
    EXPECT_DOUBLE_EQ(a.visibility, ssm);
  }
}

TEST(AdaptiveVisibilityTest, CoarseLevelsStayCloseToTheExactPenumbra) {
  const Synthetic syn(512, 0.5, 0.25);
  const auto levels = hsm_level_maps(syn.sm, syn.hsm);
  double err = 0.0, max_lambda = 0.0;
  int n = 0;
  for (int k = 0; k < 41; ++k) {
    const Receiver r = syn.receiver({-1.5123 + 3.0 * k / 40.0, 0.1});
    const AdaptiveResult a = adaptive_visibility(levels, syn.hsm, syn.light, r, {8.0, 0.05, 0.0f, Integral::Weighted});
    if (a.cls != PixelClass::Penumbra) continue;
    err += std::abs(a.visibility - syn.exact(r, Integral::Weighted));
    max_lambda = std::max(max_lambda, a.lambda);
    ++n;
  }
  ASSERT_GT(n, 10);
  EXPECT_GT(max_lambda, 2.0);  // coarse levels were used
  EXPECT_LT(err / n, 0.03);
}

TEST(AdaptiveVisibilityTest, BlendingRemovesTheStepAtALevelChange) {
  // Receivers closely spaced along a line on which lambda crosses an integer
  // for one of these thresholds (the tilted occluder makes z_occ vary).
  const Synthetic syn(512, 0.5, 0.6);
  const auto levels = hsm_level_maps(syn.sm, syn.hsm);
  int transitions = 0;
  for (double tk : {3.0, 4.2, 6.0, 8.5, 12.0, 17.0}) {
    std::vector<double> lam, blended, stepped;
    // beta wide against lambda's change between neighbouring receivers, so
    // the blending region is sampled.
    for (int k = 0; k <= 800; ++k) {
      const Receiver r = syn.receiver({-1.3 + 2.6 * k / 800.0, 0.1});
      const AdaptiveResult b = adaptive_visibility(levels, syn.hsm, syn.light, r, {tk, 0.25, 0.0f, Integral::Weighted});
      const AdaptiveResult s = adaptive_visibility(levels, syn.hsm, syn.light, r, {tk, 0.0, 0.0f, Integral::Weighted});
      lam.push_back(b.cls == PixelClass::Penumbra ? b.lambda : -1.0);
      blended.push_back(b.visibility);
      stepped.push_back(s.visibility);
    }
    for (size_t k = 1; k < lam.size(); ++k) {
      if (lam[k] < 0.0 || lam[k - 1] < 0.0 || std::floor(lam[k]) == std::floor(lam[k - 1])) continue;
      const double step = std::abs(stepped[k] - stepped[k - 1]);
      if (step < 0.01) continue;  // the two levels happen to agree here
      ++transitions;
      // Without blending the level change shows; with it both sides meet
      // halfway, so at most half the step is left.
      EXPECT_LE(std::abs(blended[k] - blended[k - 1]), 0.5 * step + 2e-3) << "tk " << tk << " at " << k;
    }
  }
  EXPECT_GT(transitions, 0);
}

}  // namespace
