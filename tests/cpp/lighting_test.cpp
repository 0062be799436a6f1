// The unshadowed irradiance of core/lighting.h against numerical integrals
// of the same emitters (no GL needed).
#include "core/lighting.h"
#include "core/polygon_irradiance.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace {

using namespace assm;

// A light of unit emission at the origin (w: the radius of a point or spot).
gpu::LightParams light_at_origin(int type, float w, const glm::vec4& direction_shape) {
  gpu::LightParams L{};
  L.position_type = glm::vec4(0.0f, 0.0f, 0.0f, float(type));
  L.emission = glm::vec4(1.0f, 1.0f, 1.0f, w);
  L.direction_shape = direction_shape;
  return L;
}

// The unit normal at p tilted by `tilt` radians from the direction to the origin.
glm::dvec3 tilted_from_light(const glm::dvec3& p, double tilt) {
  const glm::dvec3 to_light = glm::normalize(-p);
  const glm::dvec3 side = glm::normalize(glm::cross(to_light, glm::dvec3(0, 1, 0)));
  return std::cos(tilt) * to_light + std::sin(tilt) * side;
}

// A point light of radius r at the origin, intensity 1: what Cycles 3.4
// samples, the disk through the centre facing the receiver with radiance
// 1 / (pi r^2), integrated on a fine polar grid (cos at the receiver and at
// the disk over the squared distance).
// With `spot`, Cycles' spot attenuation of each disk point's direction to
// the receiver: its cosine to the axis a, smoothed over the blend.
struct Spot {
  glm::dvec3 a{0.0};
  double cos_half = -2.0, blend = 0.0;
  double operator()(const glm::dvec3& to_receiver) const {
    if (cos_half < -1.0) return 1.0;
    const double c = glm::dot(to_receiver, a), t = c - cos_half;
    if (t <= 0.0) return 0.0;
    if (t >= blend) return c;
    const double x = t / blend;
    return c * x * x * (3.0 - 2.0 * x);
  }
};

double disk_integral(float r, const glm::dvec3& p, const glm::dvec3& n, const Spot& spot = {}) {
  const glm::dvec3 nd = glm::normalize(p);
  const glm::dvec3 t1 = glm::normalize(glm::cross(nd, std::abs(nd.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0)));
  const glm::dvec3 t2 = glm::cross(nd, t1);
  constexpr int kRings = 300, kSectors = 300;
  double sum = 0.0;
  for (int i = 0; i < kRings; ++i)
    for (int k = 0; k < kSectors; ++k) {
      const double rho = r * (i + 0.5) / kRings, phi = 2.0 * std::numbers::pi * (k + 0.5) / kSectors;
      const double area = r * double(r) / kRings * 2.0 * std::numbers::pi / kSectors * (i + 0.5) / kRings;
      const glm::dvec3 d = rho * (std::cos(phi) * t1 + std::sin(phi) * t2) - p;
      const double dist2 = glm::dot(d, d);
      const glm::dvec3 l = d / std::sqrt(dist2);
      sum += std::max(glm::dot(n, l), 0.0) * std::max(glm::dot(nd, -l), 0.0) / dist2 * spot(-l) * area;
    }
  return sum / (std::numbers::pi * r * r);
}

TEST(LightingTest, APointLightsDiskIsIntegratedExactlyAboveTheHorizon) {
  const gpu::LightParams L = light_at_origin(ASSM_LIGHT_POINT, 0.25f, glm::vec4(0.0f));
  int above = 0, crossing = 0;
  for (double dist : {0.4, 1.0, 3.0})
    for (double tilt : {0.0, 0.5, 1.0, 1.3, 1.45}) {
      // The receiver below the light, its normal tilted from the light's direction.
      const glm::dvec3 p(0.3 * dist, -0.2 * dist, -dist);
      const glm::dvec3 n = tilted_from_light(p, tilt);
      const double sin_alpha = 0.25 / std::sqrt(glm::dot(p, p) + 0.0625);
      const double expected = disk_integral(0.25f, p, n);
      const double got = unshadowed_irradiance(L, glm::vec3(p), glm::vec3(n)).x;
      if (std::cos(tilt) > sin_alpha + 1e-3) {
        ++above;  // closed form: the integral itself
        EXPECT_NEAR(got, expected, 2e-4 * expected) << dist << " " << tilt;
      } else {
        ++crossing;  // the cone crosses the horizon: the spiral's quadrature
        EXPECT_NEAR(got, expected, 0.05 * expected + 1e-4) << dist << " " << tilt;
      }
    }
  EXPECT_GT(above, 5);
  EXPECT_GT(crossing, 1);
}

TEST(LightingTest, ASpotsDiskIsIntegratedExactlyWithinItsCone) {
  // A spot of radius 0.2 pointing down, half angle 40 degrees, blend 0.05
  // in cosine: receivers on the axis, off it, near the edge and past it.
  gpu::LightParams L = light_at_origin(ASSM_LIGHT_SPOT, 0.2f, glm::vec4(0.0f, 0.0f, -1.0f, 0.0f));
  L.spot_cos = float(std::cos(0.698));
  L.spot_blend = 0.05f;
  const Spot spot{{0.0, 0.0, -1.0}, std::cos(0.698), 0.05};
  int closed = 0, sampled = 0, outside = 0;
  for (double off : {0.0, 0.3, 0.6, 0.8, 0.9, 1.5, 3.0})
    for (double tilt : {0.0, 0.4, 1.0}) {
      const glm::dvec3 p(off * 1.5, 0.1, -1.5);
      const glm::dvec3 n = tilted_from_light(p, tilt);
      const double expected = disk_integral(0.2f, p, n, spot);
      const double got = unshadowed_irradiance(L, glm::vec3(p), glm::vec3(n)).x;
      // Inside the spot past the blend by the cone's half angle, above the horizon.
      const double d2 = glm::dot(p, p), sin_a = 0.2 / std::sqrt(d2 + 0.04);
      const double beta = std::acos(glm::dot(glm::normalize(p), spot.a)), alpha = std::asin(sin_a);
      if (beta > alpha && std::cos(beta - alpha) < spot.cos_half - 1e-3) {
        ++outside;  // no direction of the disk's cone is lit
        EXPECT_EQ(expected, 0.0);
        EXPECT_EQ(got, 0.0);
      } else if (std::cos(beta + alpha) > spot.cos_half + spot.blend + 1e-3 && std::cos(tilt) > sin_a + 1e-3) {
        ++closed;
        EXPECT_NEAR(got, expected, 3e-4 * expected) << off << " " << tilt;
      } else {
        ++sampled;
        EXPECT_NEAR(got, expected, 0.05 * expected + 2e-3) << off << " " << tilt;
      }
    }
  EXPECT_GT(closed, 5);
  EXPECT_GT(sampled, 1);
  EXPECT_GT(outside, 1);
  // A radius so small that float's sin^2 alpha underflows: the point limit,
  // intensity cos / d^2 times the spot's cosine, not 0.
  L.emission.w = 1e-22f;
  const glm::vec3 below(0.0f, 0.0f, -2.0f), up(0.0f, 0.0f, 1.0f);
  EXPECT_NEAR(unshadowed_irradiance(L, below, up).x, 0.25f, 1e-5f);
}

TEST(LightingTest, ADiskLightIsIntegratedExactlyAboveTheHorizon) {
  // A disk area light of radius 0.5 at the origin emitting down (-z), unit
  // radiance: its projected solid angle against a polar-grid integral of
  // the disk, for receivers on and off the axis, tilted, near and far.
  gpu::LightParams L = light_at_origin(ASSM_LIGHT_AREA, 0.0f, glm::vec4(0.0f, 0.0f, -1.0f, float(ASSM_SHAPE_ELLIPSE)));
  L.axis_u = glm::vec4(1.0f, 0.0f, 0.0f, 0.5f);
  L.axis_v = glm::vec4(0.0f, 1.0f, 0.0f, 0.5f);
  const auto integral = [](const glm::dvec3& p, const glm::dvec3& n) {
    constexpr int kRings = 300, kSectors = 300;
    double sum = 0.0;
    for (int i = 0; i < kRings; ++i)
      for (int k = 0; k < kSectors; ++k) {
        const double rho = 0.5 * (i + 0.5) / kRings, phi = 2.0 * std::numbers::pi * (k + 0.5) / kSectors;
        const double area = 0.25 / kRings * 2.0 * std::numbers::pi / kSectors * (i + 0.5) / kRings;
        const glm::dvec3 d = glm::dvec3(rho * std::cos(phi), rho * std::sin(phi), 0.0) - p;
        const double dist2 = glm::dot(d, d);
        const glm::dvec3 l = d / std::sqrt(dist2);
        sum += std::max(glm::dot(n, l), 0.0) * std::max(l.z, 0.0) / dist2 * area;  // the disk emits along -z: cos (-z).(-l)
      }
    return sum;
  };
  int exact = 0, clipped = 0;
  for (const glm::dvec3& p : {glm::dvec3(0.0, 0.0, -1.0), glm::dvec3(0.3, 0.1, -0.4), glm::dvec3(1.2, -0.5, -0.8),
                              glm::dvec3(3.0, 2.0, -1.0), glm::dvec3(0.1, 0.0, -0.05)})
    for (double tilt : {0.0, 0.6, 1.2}) {
      const glm::dvec3 n = tilted_from_light(p, tilt);
      const double expected = integral(p, n);
      const double got = unshadowed_irradiance(L, glm::vec3(p), glm::vec3(n)).x;
      // The disk's lowest point against the horizon.
      const double nz = n.z, low = glm::dot(n, -p) - 0.5 * glm::length(n - nz * glm::dvec3(0, 0, 1));
      if (low > 1e-3) {
        ++exact;
        EXPECT_NEAR(got, expected, 8e-6 * expected) << p.x << " " << p.z << " " << tilt;  // the polygon: 5e-5
      } else {
        ++clipped;  // the polygon of the disk's area, clipped to the horizon
        EXPECT_NEAR(got, expected, 0.02 * expected + 1e-4) << p.x << " " << p.z << " " << tilt;
      }
    }
  EXPECT_GT(exact, 5);
  EXPECT_GT(clipped, 1);
}

// The batch that the CPU shading calls: every receiver's irradiance equals
// the one-receiver call's to the bit, whatever its place in the batch, and
// a polygon's sum (a receiver per SIMD lane) agrees with Lambert's formula
// summed edge by edge (polygon_projected_solid_angle) for the rectangle and
// the ellipse, above the horizon and clipped to it, beside the closed forms.
TEST(LightingTest, ABatchOfReceiversGetsEachOnesIrradianceToTheBit) {
  for (const float shape : {float(ASSM_SHAPE_RECTANGLE), float(ASSM_SHAPE_ELLIPSE)}) {
    gpu::LightParams L = light_at_origin(ASSM_LIGHT_AREA, 0.0f, glm::vec4(0.0f, 0.0f, -1.0f, shape));
    L.emission = glm::vec4(2.0f, 1.0f, 0.5f, 0.0f);
    L.axis_u = glm::vec4(0.8f, 0.6f, 0.0f, 0.7f);
    L.axis_v = glm::vec4(-0.6f, 0.8f, 0.0f, 0.3f);
    std::vector<glm::vec3> p, n;
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> uni(-1.0f, 1.0f);
    for (int i = 0; i < 300; ++i) {
      // Mostly below the light, some behind it, some far (the point limit).
      const float far = i % 17 == 0 ? 400.0f : 1.0f;
      const float x = far * 2.0f * uni(rng), y = far * 2.0f * uni(rng);
      p.emplace_back(x, y, i % 11 == 0 ? 0.5f : far * (-0.05f - 2.0f * std::abs(uni(rng))));
      n.push_back(glm::normalize(glm::vec3(uni(rng), uni(rng), uni(rng) + 0.8f)));
    }
    std::vector<glm::vec3> batch(p.size());
    unshadowed_irradiance(L, p, n, batch);
    int polygon = 0, clipped = 0, zero = 0;
    for (size_t i = 0; i < p.size(); ++i) {
      const glm::vec3 one = unshadowed_irradiance(L, p[i], n[i]);
      EXPECT_EQ(batch[i].x, one.x) << i;
      EXPECT_EQ(batch[i].z, one.z) << i;
      EXPECT_EQ(batch[i].y, batch[i].x * 0.5f) << i;  // the emission's colour
      if (one.x == 0.0f) ++zero;
      if (!(glm::length(p[i]) < 100.0f) || p[i].z > 0.0f) continue;  // the closed forms
      // The corners relative to p in double, as lighting.cpp forms them.
      const glm::dvec3 d = -glm::dvec3(p[i]), u(glm::vec3(L.axis_u) * L.axis_u.w), v(glm::vec3(L.axis_v) * L.axis_v.w);
      std::vector<glm::dvec3> poly;
      const int m = shape == float(ASSM_SHAPE_ELLIPSE) ? ASSM_ELLIPSE_VERTICES : 4;
      for (int k = 0; k < m; ++k) {
        if (m == 4) {
          poly.push_back(d + (k == 1 || k == 2 ? u : -u) + (k >= 2 ? v : -v));
        } else {
          const float N = float(ASSM_ELLIPSE_VERTICES), pi = std::numbers::pi_v<float>;
          const float scale = std::sqrt(2.0f * pi / (N * std::sin(2.0f * pi / N))), a = 2.0f * pi * float(k) / N;
          poly.push_back(d + glm::dvec3(scale * (std::cos(a) * glm::vec3(u) + std::sin(a) * glm::vec3(v))));
        }
      }
      bool above = true;
      for (const glm::dvec3& c : poly) above = above && glm::dot(glm::dvec3(n[i]), c) >= 0.0;
      ++(above ? polygon : clipped);
      const double want = polygon_projected_solid_angle(poly, glm::dvec3(0.0), glm::dvec3(n[i]));
      EXPECT_NEAR(one.x, 2.0 * want, 1e-6 * want + 1e-12) << i;
    }
    EXPECT_GT(polygon, 100);
    EXPECT_GT(clipped, 10);
    EXPECT_GT(zero, 10);
  }
}

}  // namespace
