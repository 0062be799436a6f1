// Section 4.2 radial integration against brute force (no GL needed).
#include "core/radial_integration.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace {

using assm::Integral;
using assm::LightPlaneMeasure;

const std::vector<glm::dvec2> kLight = {{-1.0, -0.6}, {1.0, -0.6}, {1.0, 0.6}, {-1.0, 0.6}};

// A random star-shaped occluder polygon, clockwise (occluder on the right).
std::vector<glm::dvec2> random_occluder(std::mt19937& rng) {
  std::uniform_real_distribution<double> U(-1.5, 1.5), R(0.2, 1.0);
  const glm::dvec2 c(U(rng), U(rng) * 0.6);
  const int n = 3 + int(rng() % 6);
  std::vector<glm::dvec2> p;
  for (int i = 0; i < n; ++i) {
    const double a = -2.0 * std::numbers::pi * i / n;  // clockwise
    p.push_back(c + R(rng) * glm::dvec2(std::cos(a), std::sin(a)));
  }
  return p;
}

bool inside(const std::vector<glm::dvec2>& p, glm::dvec2 q) {
  bool in = false;
  for (size_t i = 0, j = p.size() - 1; i < p.size(); j = i++)
    if ((p[i].y > q.y) != (p[j].y > q.y) &&
        q.x < (p[j].x - p[i].x) * (q.y - p[i].y) / (p[j].y - p[i].y) + p[i].x)
      in = !in;
  return in;
}

double integrate(const std::vector<glm::dvec2>& occluder, const LightPlaneMeasure& m) {
  double v = inside(occluder, {0.0, 0.0}) ? 0.0 : m(kLight);
  for (size_t i = 0; i < occluder.size(); ++i)
    v += assm::edge_contribution(occluder[i], occluder[(i + 1) % occluder.size()], kLight, m);
  return v;
}

TEST(RadialIntegrationTest, AreaMatchesClippingAndShoelace) {
  std::mt19937 rng(11);
  const LightPlaneMeasure area{Integral::Area};
  for (int k = 0; k < 300; ++k) {
    const auto occ = random_occluder(rng);
    std::vector<glm::dvec2> ccw(occ.rbegin(), occ.rend());
    const double occluded = assm::signed_area(assm::clip_to_convex(ccw, kLight));
    const double expected = assm::signed_area(kLight) - occluded;
    EXPECT_NEAR(integrate(occ, area), expected, 1e-9) << "case " << k;
  }
}

TEST(RadialIntegrationTest, EdgesOutsideTheLightAddNothing) {
  const LightPlaneMeasure area{Integral::Area};
  EXPECT_NEAR(assm::edge_contribution({3.0, -2.0}, {3.0, 2.0}, kLight, area), 0.0, 1e-12);
  EXPECT_NEAR(assm::edge_contribution({-5.0, 1.0}, {5.0, 1.0}, kLight, area), 0.0, 1e-12);
}

TEST(RadialIntegrationTest, WeightedMatchesNumericalProjectedSolidAngle) {
  std::mt19937 rng(5);
  LightPlaneMeasure w{Integral::Weighted, {0.3, -0.2, -0.8}, glm::normalize(glm::dvec3(0.4, 0.1, 1.0))};
  for (int k = 0; k < 20; ++k) {
    const auto occ = random_occluder(rng);
    // Midpoint rule over the light of cos_r cos_l / d^2 on unoccluded points.
    const int n = 400;
    double sum = 0.0;
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b) {
        const glm::dvec2 x(-1.0 + 2.0 * (a + 0.5) / n, -0.6 + 1.2 * (b + 0.5) / n);
        if (inside(occ, x)) continue;
        const glm::dvec3 d = glm::dvec3(x, 0.0) - w.receiver;
        const double d2 = glm::dot(d, d);
        sum += std::max(0.0, glm::dot(w.normal, d)) / std::sqrt(d2) * (-w.receiver.z) / std::sqrt(d2) / d2;
      }
    const double expected = sum * 2.0 * 1.2 / (double(n) * n);
    EXPECT_NEAR(integrate(occ, w), expected, 2e-3 * w(kLight)) << "case " << k;
  }
}

}  // namespace

namespace {

TEST(RadialIntegrationTest, SegmentsMissingTheLightAreFoundAndAddNothing) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> U(-3.0, 3.0);
  int misses = 0;
  for (int k = 0; k < 2000; ++k) {
    const glm::dvec2 a(U(rng), U(rng)), b(U(rng), U(rng));
    // Brute force: sample the segment densely and test each point.
    bool hits = false;
    for (int s = 0; s <= 2000 && !hits; ++s) {
      const glm::dvec2 q = a + (b - a) * (s / 2000.0);
      hits = std::abs(q.x) < 1.0 && std::abs(q.y) < 0.6;
    }
    const bool miss = assm::segment_misses_light(a, b, kLight);
    if (miss) {
      EXPECT_FALSE(hits) << k;
      ++misses;
      // And such an edge adds nothing, computed the long way round.
      const std::array<glm::dvec2, 3> tri = {glm::dvec2(0.0), a, b};
      const LightPlaneMeasure area{Integral::Area};
      EXPECT_NEAR(area(assm::clip_to_convex(tri, kLight)) - area(assm::light_wedge(a, b, kLight)), 0.0, 1e-9);
    }
  }
  EXPECT_GT(misses, 500);
}

}  // namespace

namespace {

// Round lights: the exact ellipse, against brute force on a fine grid.
const glm::dvec2 kAxes(1.0, 0.6);

double integrate_round(const std::vector<glm::dvec2>& occluder, const LightPlaneMeasure& m) {
  double v = inside(occluder, {0.0, 0.0}) ? 0.0 : assm::round_light_measure(kAxes, m);
  for (size_t i = 0; i < occluder.size(); ++i)
    v += assm::round_edge_contribution(occluder[i], occluder[(i + 1) % occluder.size()], kAxes, m);
  return v;
}

// Midpoint rule over the ellipse's bounding box: the unoccluded area, or the
// projected solid angle from the receiver (cos_r cos_l / d^2).
double brute_round(const std::vector<glm::dvec2>& occ, const LightPlaneMeasure& m, int n) {
  double sum = 0.0;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) {
      const glm::dvec2 x(kAxes.x * (-1.0 + 2.0 * (a + 0.5) / n), kAxes.y * (-1.0 + 2.0 * (b + 0.5) / n));
      if (glm::dot(x / kAxes, x / kAxes) > 1.0 || inside(occ, x)) continue;
      if (m.integral == Integral::Area) {
        sum += 1.0;
        continue;
      }
      const glm::dvec3 d = glm::dvec3(x, 0.0) - m.receiver;
      const double d2 = glm::dot(d, d);
      sum += std::max(0.0, glm::dot(m.normal, d)) / std::sqrt(d2) * (-m.receiver.z) / std::sqrt(d2) / d2;
    }
  return sum * 4.0 * kAxes.x * kAxes.y / (double(n) * n);
}

TEST(RoundLightTest, FullMeasures) {
  EXPECT_NEAR(assm::round_light_measure(kAxes, {Integral::Area}), std::numbers::pi * 0.6, 1e-12);
  const LightPlaneMeasure w{Integral::Weighted, {0.2, 0.1, -1.5}, glm::normalize(glm::dvec3(0.2, -0.1, 1.0))};
  EXPECT_NEAR(assm::round_light_measure(kAxes, w), brute_round({}, w, 1200), 1e-3 * assm::round_light_measure(kAxes, w));
}

TEST(RoundLightTest, AreaIsExactAgainstBruteForce) {
  std::mt19937 rng(21);
  const LightPlaneMeasure area{Integral::Area};
  for (int k = 0; k < 60; ++k) {
    const auto occ = random_occluder(rng);
    EXPECT_NEAR(integrate_round(occ, area), brute_round(occ, area, 1000), 4e-3) << "case " << k;
  }
  // An edge outside the ellipse adds nothing; a chord adds the segment
  // between it and the rim: at y = b / 2 it cuts 120 degrees of the mapped
  // disk, (theta - sin theta) / 2 times a b, positive as it turns clockwise.
  EXPECT_EQ(assm::round_edge_contribution({2.0, 2.0}, {-2.0, 2.0}, kAxes, area), 0.0);
  const double theta = 2.0 * std::numbers::pi / 3.0;
  EXPECT_NEAR(assm::round_edge_contribution({-2.0, 0.3}, {2.0, 0.3}, kAxes, area),
              0.6 * 0.5 * (theta - std::sin(theta)), 1e-9);
}

TEST(RoundLightTest, WeightedMatchesNumericalProjectedSolidAngle) {
  std::mt19937 rng(8);
  // One receiver facing the light, one tilted so that the horizon cuts it.
  for (const glm::dvec3 n : {glm::dvec3(0.1, 0.2, 1.0), glm::dvec3(3.0, 0.0, 1.0)}) {
    const LightPlaneMeasure w{Integral::Weighted, {0.3, -0.2, -0.8}, glm::normalize(n)};
    for (int k = 0; k < 12; ++k) {
      const auto occ = random_occluder(rng);
      EXPECT_NEAR(integrate_round(occ, w), brute_round(occ, w, 500), 3e-3 * assm::round_light_measure(kAxes, w))
          << "case " << k;
    }
  }
}

}  // namespace
