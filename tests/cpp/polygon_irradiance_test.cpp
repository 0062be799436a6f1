// Lambert's polygon formula against numerical integration (no GL needed).
#include "core/lambert_sum.h"
#include "core/polygon_irradiance.h"

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace {

// Midpoint-rule integral of cos_r * cos_l / d^2 over the light, with the
// receiver's cosine clamped at zero: the projected solid angle by definition.
double brute_force(const glm::dvec3& c, const glm::dvec3& u, const glm::dvec3& v,
                   const glm::dvec3& p, const glm::dvec3& n, int steps = 600) {
  const glm::dvec3 ln = glm::normalize(glm::cross(u, v));
  const double dA = glm::length(glm::cross(u, v)) * 4.0 / (double(steps) * steps);
  double sum = 0.0;
  for (int i = 0; i < steps; ++i)
    for (int j = 0; j < steps; ++j) {
      const double s = -1.0 + (i + 0.5) * 2.0 / steps, t = -1.0 + (j + 0.5) * 2.0 / steps;
      const glm::dvec3 x = c + s * u + t * v;
      const glm::dvec3 d = x - p;
      const double d2 = glm::dot(d, d);
      const glm::dvec3 w = d / std::sqrt(d2);
      sum += std::max(glm::dot(n, w), 0.0) * std::abs(glm::dot(ln, w)) / d2 * dA;
    }
  return sum;
}

double closed_form(const glm::dvec3& c, const glm::dvec3& u, const glm::dvec3& v,
                   const glm::dvec3& p, const glm::dvec3& n) {
  const std::vector<glm::dvec3> quad = {c - u - v, c + u - v, c + u + v, c - u + v};
  return assm::polygon_projected_solid_angle(quad, p, n);
}

// Known closed form: a point under the corner of a parallel a x b rectangle at
// height h has form factor (1/2pi)[A/sqrt(1+A^2) atan(B/sqrt(1+A^2)) + (A<->B)].
TEST(PolygonIrradianceTest, ParallelRectangleMatchesTextbookFormFactor) {
  const double a = 1.5, b = 0.5, h = 2.0, A = a / h, B = b / h;
  const double F = (A / std::sqrt(1 + A * A) * std::atan(B / std::sqrt(1 + A * A)) +
                    B / std::sqrt(1 + B * B) * std::atan(A / std::sqrt(1 + B * B))) /
                   (2 * std::numbers::pi);
  const std::vector<glm::dvec3> rect = {{0, 0, h}, {a, 0, h}, {a, b, h}, {0, b, h}};
  EXPECT_NEAR(assm::polygon_projected_solid_angle(rect, {0, 0, 0}, {0, 0, 1}), std::numbers::pi * F, 1e-12);
}

TEST(PolygonIrradianceTest, RandomConfigurationsMatchNumericalIntegration) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int k = 0; k < 20; ++k) {
    const glm::dvec3 c(U(rng), U(rng), 1.5 + U(rng));
    const glm::dvec3 u = glm::dvec3(0.2 + 0.5 * std::abs(U(rng)), 0.3 * U(rng), 0.2 * U(rng));
    const glm::dvec3 v = glm::normalize(glm::cross(glm::dvec3(0.1 * U(rng), 0.1 * U(rng), 1), u)) *
                         (0.2 + 0.5 * std::abs(U(rng)));
    // Receiver normals from straight up to grazing, so the light straddles
    // the horizon in some cases and the clipping is exercised.
    const glm::dvec3 n = glm::normalize(glm::dvec3(2.0 * U(rng), 2.0 * U(rng), 0.3 + U(rng)));
    const glm::dvec3 p(0.3 * U(rng), 0.3 * U(rng), 0.0);
    const double expected = brute_force(c, u, v, p, n);
    EXPECT_NEAR(closed_form(c, u, v, p, n), expected, 2e-4 + 2e-3 * expected) << "case " << k;
  }
}

TEST(PolygonIrradianceTest, BelowTheHorizonGivesNothing) {
  EXPECT_EQ(closed_form({0, 0, -1}, {0.5, 0, 0}, {0, 0.5, 0}, {0, 0, 0}, {0, 0, 1}), 0.0);
}

TEST(PolygonIrradianceTest, WholeSkyGivesPi) {
  // A huge square just above the receiver covers almost the full hemisphere.
  const double e = closed_form({0, 0, 1e-3}, {1e3, 0, 0}, {0, 1e3, 0}, {0, 0, 0}, {0, 0, 1});
  EXPECT_NEAR(e, std::numbers::pi, 1e-5);
}

TEST(PolygonIrradianceTest, WindingDoesNotMatter) {
  const std::vector<glm::dvec3> ccw = {{-1, -1, 2}, {1, -1, 2}, {1, 1, 2}, {-1, 1, 2}};
  const std::vector<glm::dvec3> cw(ccw.rbegin(), ccw.rend());
  const glm::dvec3 n = glm::normalize(glm::dvec3(0.3, 0.1, 1));
  EXPECT_DOUBLE_EQ(assm::polygon_projected_solid_angle(ccw, {0, 0, 0}, n),
                   assm::polygon_projected_solid_angle(cw, {0, 0, 0}, n));
}

// The SIMD sum against libm's atan2, edge by edge: angles from a hair above
// 0 to a hair below pi (both sides of the octant switches), every count of
// edges up to the largest (the padded tail), edges in line left out.
TEST(PolygonIrradianceTest, LambertSumMatchesLibmEdgeByEdge) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const glm::dvec3 normal = glm::normalize(glm::dvec3(0.2, -0.4, 1.0));
  for (int n = 0; n <= assm::kMaxLambertEdges; ++n) {
    assm::LambertEdges edges;
    double expected = 0.0, scale = 0.0;
    for (int i = 0; i < n; ++i) {
      const double angle = std::numbers::pi * std::pow(10.0, -6.0 * std::abs(U(rng)));  // 1e-6 pi .. pi
      const double theta = (i % 2 ? angle : std::numbers::pi - angle);
      const glm::dvec3 a = glm::normalize(glm::dvec3(U(rng), U(rng), U(rng))) * (0.5 + std::abs(U(rng)));
      const glm::dvec3 ortho = glm::normalize(glm::cross(a, glm::dvec3(U(rng), U(rng), U(rng))));
      const glm::dvec3 b = (std::cos(theta) * glm::normalize(a) + std::sin(theta) * ortho) * (0.5 + std::abs(U(rng)));
      const glm::dvec3 x = glm::cross(a, b);
      const double s = glm::length(x);
      edges.push(a, b, normal);
      expected += std::atan2(s, glm::dot(a, b)) / s * glm::dot(normal, x);
      scale += std::abs(std::atan2(s, glm::dot(a, b)) / s * glm::dot(normal, x));
    }
    edges.push(glm::dvec3(1, 2, 3), glm::dvec3(2, 4, 6), normal);  // in line: nothing
    ASSERT_EQ(edges.n, n);
    EXPECT_NEAR(assm::lambert_sum(edges), expected, 1e-14 * scale + 1e-300) << n << " edges";
  }
}

// LambertTerms, the contour walk's batch of light-plane edges, against
// each term from libm: every count up to three flushes (the neutral tail,
// the full batch), angles from 1e-9 to nearly pi (the walk's contour edges
// subtend a texel, its chain ends' rays wide angles), edges in line with
// the receiver adding nothing, and the caller's own additions kept.
TEST(PolygonIrradianceTest, LambertTermsMatchLibmTermByTerm) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const glm::dvec3 receiver(0.3, -0.2, -2.5), normal = glm::normalize(glm::dvec3(0.1, 0.3, 1.0));
  for (int n = 0; n <= 3 * assm::LambertTerms::kCapacity + 1; n += 1 + n / 16) {
    assm::LambertTerms terms;
    terms.receiver = receiver;
    terms.normal = normal;
    terms.total = 0.25;
    double expected = 0.25, scale = 0.25;
    for (int i = 0; i < n; ++i) {
      const glm::dvec2 u(U(rng), U(rng));
      const double length = std::pow(10.0, -9.0 * std::abs(U(rng))) * 3.0;
      const double turn = std::numbers::pi * U(rng);
      const glm::dvec2 v = u + length * glm::dvec2(std::cos(turn), std::sin(turn));
      const double w = U(rng);
      terms.push(u.x, u.y, v.x, v.y, w);
      const glm::dvec3 a = glm::dvec3(u, 0.0) - receiver, b = glm::dvec3(v, 0.0) - receiver;
      const glm::dvec3 x = glm::cross(a, b);
      const double s = glm::length(x);
      const double term = s > 0.0 ? w * std::atan2(s, glm::dot(a, b)) / s * glm::dot(normal, x) : 0.0;
      expected += term;
      scale += std::abs(term);
    }
    terms.push(0.5, 0.5, 0.5, 0.5, 1.0);  // a point: nothing
    EXPECT_NEAR(terms.sum(), expected, 1e-14 * scale) << n << " terms";
    EXPECT_EQ(terms.n, 0) << n << " terms";
  }
}

// LambertTerms::each, the chain's border terms one by one: each term as
// libm's, for every count up to a full batch, none summed.
TEST(PolygonIrradianceTest, LambertTermsEachMatchesLibm) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const glm::dvec3 receiver(-0.4, 0.1, -1.5), normal = glm::normalize(glm::dvec3(-0.2, 0.1, 1.0));
  for (int n = 0; n <= assm::LambertTerms::kCapacity; ++n) {
    assm::LambertTerms terms;
    terms.receiver = receiver;
    terms.normal = normal;
    std::vector<double> expected;
    for (int i = 0; i < n; ++i) {
      const glm::dvec2 u(U(rng), U(rng)), v(U(rng), U(rng));
      terms.push(u.x, u.y, v.x, v.y, 0.5);
      const glm::dvec3 a = glm::dvec3(u, 0.0) - receiver, b = glm::dvec3(v, 0.0) - receiver;
      const glm::dvec3 x = glm::cross(a, b);
      const double s = glm::length(x);
      expected.push_back(0.5 * std::atan2(s, glm::dot(a, b)) / s * glm::dot(normal, x));
    }
    std::vector<double> each(size_t(n) + assm::kLambertLanes, -1.0);
    terms.each(each.data());
    for (int i = 0; i < n; ++i)
      EXPECT_NEAR(each[size_t(i)], expected[size_t(i)], 1e-14 * (1.0 + std::abs(expected[size_t(i)]))) << i;
    EXPECT_EQ(terms.total, 0.0);
    EXPECT_EQ(terms.n, n);
  }
}

// The closed polygon's sum a vector of edges at a time is push() and
// lambert_sum() to the bit, for every count of edges (the neutral tail) and
// shapes from round lights' chords to wide fans; an edge in line with the
// receiver hands back to push(). all_above is the scalar dot test.
TEST(PolygonIrradianceTest, PolygonSumIsPushAndSumToTheBit) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int n = 1; n <= 126; ++n)
    for (int shape = 0; shape < 3; ++shape) {
      const glm::dvec3 normal = glm::normalize(glm::dvec3(U(rng), U(rng), 1.0 + std::abs(U(rng))));
      const glm::dvec3 receiver(U(rng), U(rng), -0.5 - 3.0 * std::abs(U(rng)));
      std::vector<glm::dvec3> v;
      for (int i = 0; i < n; ++i) {
        const double t = 2.0 * std::numbers::pi * i / n;
        const glm::dvec2 q = shape == 0   ? glm::dvec2(0.3 * std::cos(t), 0.2 * std::sin(t))  // an ellipse's chords
                             : shape == 1 ? glm::dvec2(U(rng), U(rng))                        // anything
                                          : glm::dvec2(2.0 * std::cos(t), 2.0 * std::sin(t)); // wide angles
        v.push_back(glm::dvec3(q, 0.0) - receiver);
      }
      assm::LambertEdges edges;
      for (int i = 0; i < n; ++i) edges.push(v[size_t(i)], v[size_t((i + 1) % n)], normal);
      const double want = edges.n > 0 ? assm::lambert_sum(edges) : 0.0;
      std::vector<glm::dvec3> closed = v;
      closed.resize(size_t(n) + assm::kLambertLanes + 1, v[0]);
      double got = -1.0;
      if (edges.n == n) {
        ASSERT_TRUE(assm::lambert_polygon_sum(closed.data(), n, normal, got)) << n;
        EXPECT_EQ(got, want) << n << " edges, shape " << shape;
      } else {
        EXPECT_FALSE(assm::lambert_polygon_sum(closed.data(), n, normal, got)) << n;
      }
      bool above = true;
      for (const glm::dvec3& x : v) above = above && glm::dot(normal, x) >= 0.0;
      EXPECT_EQ(assm::all_above(closed.data(), n, normal), above) << n;
      // A vertex just below the plane, anywhere in the polygon.
      const size_t k = size_t(n) / 2;
      closed[k] -= normal * (glm::dot(normal, closed[k]) + 1e-9);
      EXPECT_FALSE(assm::all_above(closed.data(), n, normal)) << n;
    }
  // In line with the receiver: push() leaves the edge out, the vector sum refuses.
  std::vector<glm::dvec3> line = {{1, 2, 3}, {2, 4, 6}, {0, 1, 1}};
  line.resize(3 + assm::kLambertLanes + 1, line[0]);
  double sum = 0.0;
  EXPECT_FALSE(assm::lambert_polygon_sum(line.data(), 3, glm::dvec3(0, 0, 1), sum));
}

// Lambert's edge factor from |a x b|^2 (the walk's edges): libm's
// atan2(s, c) / s to rounding, on both sides of the series' switch
// at 1/16 rad and for angles up to nearly pi.
TEST(PolygonIrradianceTest, EdgeFactorFromTheSquaredSineMatchesLibm) {
  int series = 0, libm = 0;
  for (int k = 0; k <= 2000; ++k) {
    const double angle = std::numbers::pi * std::pow(10.0, -7.0 + 7.0 * k / 2000.0) * 0.999;  // 1e-7 pi .. pi
    for (const double length : {1e-3, 1.0, 40.0}) {
      const double s = std::sin(angle) * length, c = std::cos(angle) * length;
      if (!(s > 0.0)) continue;
      const double want = std::atan2(s, c) / s;
      EXPECT_NEAR(assm::angle_over_sine_squared(s * s, c), want, 1e-14 * std::abs(want)) << angle;
      (c > 0.0 && s < 0.0625 * c ? series : libm) += 1;
    }
  }
  EXPECT_GT(series, 1000);  // both branches are tested
  EXPECT_GT(libm, 1000);
}

}  // namespace
