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

// A closed contour (its vertices shared by two edges each: no chain end)
// sums to the same as edge_contribution over its edges.
TEST(ChainIntegralTest, ClosedContoursCancelSharedVertices) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> C(-1.2, 1.2), R(0.15, 1.1);
  for (const auto* light : {&kRect, &kHexagon})
    for (const LightPlaneMeasure& m : measures()) {
      const ChainIntegral chain(*light, m);
      for (int k = 0; k < 300; ++k) {
        const glm::dvec2 c(C(rng), C(rng));
        const int n = 3 + int(rng() % 40);
        std::vector<glm::dvec2> p;
        for (int i = 0; i < n; ++i) {
          const double t = -2.0 * std::numbers::pi * i / n;
          p.push_back(c + R(rng) * glm::dvec2(std::cos(t), std::sin(t)));
        }
        double expected = 0.0, sum = 0.0;
        for (int i = 0; i < n; ++i) {
          expected += assm::edge_contribution(p[size_t(i)], p[size_t((i + 1) % n)], *light, m);
          sum += chain.edge(p[size_t(i)], p[size_t((i + 1) % n)], false, false);
        }
        EXPECT_NEAR(sum, expected, 1e-9) << "contour " << k;
      }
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

}  // namespace
