// Section 4.2's radial integration summed along contours (ChainIntegral)
// against edge_contribution, edge by edge and over closed contours (no GL).
#include "core/chain_integral.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace {

using assm::ChainIntegral;
using assm::Integral;
using assm::LightPlaneMeasure;

const std::vector<glm::dvec2> kRect = {{-1.0, -0.6}, {1.0, -0.6}, {1.0, 0.6}, {-1.0, 0.6}};
// A convex hexagon whose centre is off its centroid, so sectors differ.
const std::vector<glm::dvec2> kHexagon = {{-0.4, -0.9}, {0.9, -0.7}, {1.3, 0.1},
                                          {0.6, 0.9},   {-0.7, 0.8}, {-1.0, -0.2}};

std::vector<LightPlaneMeasure> measures() {
  return {{Integral::Area},
          {Integral::Weighted, {0.3, -0.2, -0.8}, glm::normalize(glm::dvec3(0.4, 0.1, 1.0))},
          {Integral::Weighted, {-1.5, 0.4, -0.3}, glm::normalize(glm::dvec3(0.7, -0.2, 1.0))}};
}

// With both end points marked as chain ends, one edge's share is exactly
// edge_contribution: inside, outside, crossing the border, in line with the
// centre, across corner 0's ray.
TEST(ChainIntegralTest, OneEdgeWithBothEndsIsEdgeContribution) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(-1.6, 1.6);
  for (const auto* light : {&kRect, &kHexagon})
    for (const LightPlaneMeasure& m : measures()) {
      const ChainIntegral chain(*light, m);
      ASSERT_TRUE(chain.usable());
      for (int k = 0; k < 4000; ++k) {
        glm::dvec2 a(U(rng), U(rng)), b(U(rng), U(rng));
        if (k % 7 == 0) b = a * 0.3;                               // in line with the centre
        if (k % 11 == 0) b = (*light)[0] * 1.5, a = (*light)[0] * 0.2 + glm::dvec2(0.0, 0.3);  // across corner 0's ray
        const double expected = assm::edge_contribution(a, b, *light, m);
        EXPECT_NEAR(chain.edge(a, b, true, true), expected, 1e-10) << "edge " << k;
      }
    }
}

// A random closed contour, clockwise, of 3 to 2 + more vertices: a centre
// drawn from `centre` per coordinate, each vertex at a radius from `radius`.
std::vector<glm::dvec2> random_contour(std::mt19937& rng, std::uniform_real_distribution<double>& centre,
                                       std::uniform_real_distribution<double>& radius, int more) {
  const glm::dvec2 c(centre(rng), centre(rng));
  const int n = 3 + int(rng() % unsigned(more));
  std::vector<glm::dvec2> p;
  for (int i = 0; i < n; ++i) {
    const double t = -2.0 * std::numbers::pi * i / n;
    p.push_back(c + radius(rng) * glm::dvec2(std::cos(t), std::sin(t)));
  }
  return p;
}

// `count` random closed contours (their vertices shared by two edges
// each: no chain end) sum along `chain` to the same as edge_contribution
// over their edges of `light` with measure m.
void expect_closed_contours(const ChainIntegral& chain, const std::vector<glm::dvec2>& light,
                            const LightPlaneMeasure& m, std::mt19937& rng, std::uniform_real_distribution<double>& C,
                            std::uniform_real_distribution<double>& R, int count) {
  for (int k = 0; k < count; ++k) {
    const std::vector<glm::dvec2> p = random_contour(rng, C, R, 40);
    const int n = int(p.size());
    double expected = 0.0, sum = 0.0;
    for (int i = 0; i < n; ++i) {
      expected += assm::edge_contribution(p[size_t(i)], p[size_t((i + 1) % n)], light, m);
      sum += chain.edge(p[size_t(i)], p[size_t((i + 1) % n)], false, false);
    }
    EXPECT_NEAR(sum, expected, 1e-9) << "contour " << k;
  }
}

// A closed contour (its vertices shared by two edges each: no chain end)
// sums to the same as edge_contribution over its edges.
TEST(ChainIntegralTest, ClosedContoursCancelSharedVertices) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> C(-1.2, 1.2), R(0.15, 1.1);
  for (const auto* light : {&kRect, &kHexagon})
    for (const LightPlaneMeasure& m : measures()) {
      expect_closed_contours(ChainIntegral(*light, m), *light, m, rng, C, R, 300);
    }
}

// An open chain needs G at its two ends only.
TEST(ChainIntegralTest, OpenChainsNeedTheirEndsOnly) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> U(-1.5, 1.5);
  const LightPlaneMeasure m = measures()[1];
  const ChainIntegral chain(kHexagon, m);
  for (int k = 0; k < 300; ++k) {
    const int n = 2 + int(rng() % 20);
    std::vector<glm::dvec2> p;
    for (int i = 0; i <= n; ++i) p.push_back({U(rng), U(rng)});
    double expected = 0.0, sum = 0.0;
    for (int i = 0; i < n; ++i) {
      expected += assm::edge_contribution(p[size_t(i)], p[size_t(i + 1)], kHexagon, m);
      sum += chain.edge(p[size_t(i)], p[size_t(i + 1)], i == 0, i == n - 1);
    }
    EXPECT_NEAR(sum, expected, 1e-9) << "chain " << k;
  }
}

TEST(ChainIntegralTest, NotUsableWhereTheLightCrossesTheHorizon) {
  const LightPlaneMeasure tilted{Integral::Weighted, {0.0, 0.0, -0.1}, glm::normalize(glm::dvec3(1.0, 0.0, 0.2))};
  EXPECT_FALSE(ChainIntegral(kRect, tilted).usable());
  EXPECT_TRUE(ChainIntegral(kRect, {Integral::Area}).usable());
}

// A light that the receiver's horizon (and a facet's plane) cuts, clipped
// to them first (clip_to_measure): its chain sums are the clipped measure's,
// edge by edge and over closed contours, as edge_contribution gives them
// from the whole light with the clipping measure.
TEST(ChainIntegralTest, ALightClippedToTheHorizonSumsAsTheClippedMeasure) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(-1.6, 1.6), C(-1.2, 1.2), R(0.15, 1.1);
  // Normals leaning so that the horizon crosses the light beside its centre.
  const std::vector<LightPlaneMeasure> cut = {
      {Integral::Weighted, {0.1, 0.0, -0.3}, glm::normalize(glm::dvec3(1.0, 0.0, 0.5))},
      {Integral::Weighted, {-0.2, 0.3, -0.4}, glm::normalize(glm::dvec3(-0.3, 1.0, 1.2))},
      {Integral::Weighted, {0.1, 0.0, -0.3}, glm::normalize(glm::dvec3(1.0, 0.0, 0.5)),
       glm::normalize(glm::dvec3(-1.0, 0.4, 0.3))}};  // a facet's plane too
  int clipped = 0;
  for (const auto* light : {&kRect, &kHexagon})
    for (const LightPlaneMeasure& m : cut) {
      ASSERT_FALSE(ChainIntegral(*light, m).usable());
      assm::ClipPolygon above;
      ASSERT_TRUE(assm::clip_to_measure(*light, m, 1e-3, above));
      ++clipped;
      ASSERT_LT(std::abs(assm::signed_area(above.span())), std::abs(assm::signed_area(*light)) - 0.05);
      LightPlaneMeasure plain = m;
      plain.facet = glm::dvec3(0.0);
      const ChainIntegral chain(above.span(), plain, true);
      ASSERT_TRUE(chain.usable());
      EXPECT_NEAR(chain.light_measure(), m(*light), 1e-12);
      for (int k = 0; k < 2000; ++k) {
        const glm::dvec2 a(U(rng), U(rng)), b(U(rng), U(rng));
        EXPECT_NEAR(chain.edge(a, b, true, true), assm::edge_contribution(a, b, *light, m), 1e-10) << "edge " << k;
      }
      expect_closed_contours(chain, *light, m, rng, C, R, 100);
    }
  EXPECT_EQ(clipped, 6);
  // Not where the horizon passes through the centre, nor where nothing cuts.
  assm::ClipPolygon out;
  const LightPlaneMeasure through{Integral::Weighted, {0.0, 0.0, -0.3}, glm::dvec3(1.0, 0.0, 0.0)};
  EXPECT_FALSE(assm::clip_to_measure(kRect, through, 1e-3, out));
  EXPECT_FALSE(assm::clip_to_measure(kRect, measures()[1], 1e-3, out));
  EXPECT_FALSE(assm::clip_to_measure(kRect, {Integral::Area}, 1e-3, out));
}

// Round lights: RoundChain against round_edge_contribution, on a disk and
// an ellipse, for single edges (both ends marked), closed contours and open
// chains, including edges in line with the centre (which
// round_edge_contribution drops) and edges sweeping several arc steps.
const glm::dvec2 kRoundAxes[] = {{0.8, 0.8}, {1.1, 0.5}};

std::vector<LightPlaneMeasure> round_measures() {
  return {{Integral::Weighted, {0.3, -0.2, -0.8}, glm::normalize(glm::dvec3(0.4, 0.1, 1.0))},
          {Integral::Weighted, {-0.9, 0.4, -0.6}, glm::normalize(glm::dvec3(0.5, -0.2, 1.0))}};
}

// f(axes, m, chain) for each round light of these tests and each receiver.
template <class F>
void for_each_round_chain(F&& f) {
  for (const glm::dvec2& axes : kRoundAxes)
    for (const LightPlaneMeasure& m : round_measures()) f(axes, m, assm::RoundChain(axes, m));
}

TEST(RoundChainTest, OneEdgeWithBothEndsIsRoundEdgeContribution) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(-1.4, 1.4);
  for_each_round_chain([&](const glm::dvec2& axes, const LightPlaneMeasure& m, const assm::RoundChain& chain) {
    ASSERT_TRUE(chain.usable());
    for (int k = 0; k < 4000; ++k) {
      glm::dvec2 a(U(rng), U(rng)), b(U(rng), U(rng));
      if (k % 7 == 0) b = a * 0.3;  // in line with the centre
      if (k % 5 == 0) b = a + 0.02 * glm::dvec2(U(rng), U(rng));  // short: one arc step
      EXPECT_NEAR(chain.edge(a, b, true, true), assm::round_edge_contribution(a, b, axes, m), 1e-10)
          << "edge " << k;
    }
  });
}

TEST(RoundChainTest, ClosedContoursAndOpenChainsSumAsRoundEdgeContribution) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> C(-0.9, 0.9), R(0.05, 1.0), U(-1.3, 1.3);
  for_each_round_chain([&](const glm::dvec2& axes, const LightPlaneMeasure& m, const assm::RoundChain& chain) {
    for (int k = 0; k < 300; ++k) {
      std::vector<glm::dvec2> p = random_contour(rng, C, R, 60);
      const int n = int(p.size());
      if (k % 4 == 0) p[1] = p[0] * 0.5;  // an edge in line with the centre, inside the disk
      double expected = 0.0, closed = 0.0;
      for (int i = 0; i < n; ++i) {
        expected += assm::round_edge_contribution(p[size_t(i)], p[size_t((i + 1) % n)], axes, m);
        closed += chain.edge(p[size_t(i)], p[size_t((i + 1) % n)], false, false);
      }
      EXPECT_NEAR(closed, expected, 1e-9) << "contour " << k;
      // The same vertices as an open chain (ends marked).
      double open_expected = 0.0, open = 0.0;
      for (int i = 0; i + 1 < n; ++i) {
        open_expected += assm::round_edge_contribution(p[size_t(i)], p[size_t(i + 1)], axes, m);
        open += chain.edge(p[size_t(i)], p[size_t(i + 1)], i == 0, i + 2 == n);
      }
      EXPECT_NEAR(open, open_expected, 1e-9) << "chain " << k;
    }
  });
}

// Edges with both ends beyond one side of the ellipse's bounding box add
// exactly nothing, long or short; those that reach back inside it by a hair
// are still measured as round_edge_contribution measures them.
TEST(RoundChainTest, EdgesBeyondTheBoundingBoxAddNothing) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for_each_round_chain([&](const glm::dvec2& axes, const LightPlaneMeasure& m, const assm::RoundChain& chain) {
    int measured = 0;
    for (int k = 0; k < 2000; ++k) {
      const int side = k % 4;
      const glm::dvec2 out = side == 0   ? glm::dvec2(1, 0)
                             : side == 1 ? glm::dvec2(-1, 0)
                             : side == 2 ? glm::dvec2(0, 1)
                                         : glm::dvec2(0, -1);
      const glm::dvec2 along(out.y, out.x), half = out * axes;
      const double reach = std::pow(10.0, 6.0 * std::abs(U(rng)));  // up to a million light radii along the side
      const glm::dvec2 a = half * (1.0 + 1e-8 + std::abs(U(rng))) + along * reach * U(rng);
      const glm::dvec2 b = half * (1.0 + 1e-8 + std::abs(U(rng))) + along * reach * U(rng);
      EXPECT_EQ(chain.edge(a, b, true, true), 0.0) << "edge " << k;
      EXPECT_EQ(assm::round_edge_contribution(a, b, axes, m), 0.0) << "edge " << k;
      // From within a few radii beyond the side to just inside the ellipse.
      const glm::dvec2 near = half * (1.0 + 1e-8 + std::abs(U(rng))) + along * 2.0 * U(rng);
      const glm::dvec2 in = half * (1.0 - 1e-6) + along * 1e-4 * U(rng);
      const double want = assm::round_edge_contribution(near, in, axes, m);
      EXPECT_NEAR(chain.edge(near, in, true, true), want, 1e-10) << "edge " << k;
      measured += want != 0.0;
    }
    EXPECT_GT(measured, 1000);  // the edges reaching inside do add something
  });
}

TEST(RoundChainTest, UsableOnlyWithTheWholeEllipseAboveTheHorizon) {
  const LightPlaneMeasure tilted{Integral::Weighted, {0.0, 0.0, -0.1}, glm::normalize(glm::dvec3(1.0, 0.0, 0.2))};
  EXPECT_FALSE(assm::RoundChain({0.8, 0.8}, tilted).usable());
  EXPECT_FALSE(assm::RoundChain({0.8, 0.8}, {Integral::Area}).usable());  // its closed form is cheaper
  EXPECT_TRUE(assm::RoundChain({0.8, 0.8}, round_measures()[0]).usable());
}

}  // namespace
