// Section 4.2's back-projection kept bounded (core/visibility_terms.h
// bounded_edge and bounded_polygon): for lights with a radius, whose disk
// faces p and leans from the map's plane, a sample closer to the map than p
// can lie behind p's plane parallel to the disk. It is on no ray from p to
// the light and must not shadow p, while a plain back-projection lifts it
// through p onto the light's far side. No GL needed.
#include "core/soft_visibility.h"
#include "core/visibility_terms.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <random>

namespace assm {
namespace {

using detail::LiftedPoint;

// A sphere light of radius 2 at the origin, receiver p near the corner of
// a 90-degree map (the direction to the light 53 degrees off the map's
// axis), on a floor facing the map's axis.
struct CornerReceiver {
  LightShape light;
  Receiver r;
  glm::dvec3 p_plane;
  glm::dvec2 bound;
  CornerReceiver() {
    light.polygon = {{-2.0, -2.0}, {2.0, -2.0}, {2.0, 2.0}, {-2.0, 2.0}};
    light.half_extent = {2.0, 2.0};
    light.round_axes = {2.0, 2.0};
    light.plane = ASSM_PLANE_SPHERE;
    r.p = {1.9, 1.9, -2.0};
    r.n = {0.0, 0.0, 1.0};
    r.set_light_plane(ASSM_PLANE_SPHERE);
    p_plane = r.to_plane(r.p);
    bound = detail::lift_bound(light);
  }
  // How far the light-space point x lies in front of p's plane parallel to
  // the disk (> 0: between that plane and the light).
  double ahead(const glm::dvec3& x) const { return r.to_plane(x).z - p_plane.z; }
  LiftedPoint lift(const glm::dvec3& x) const { return detail::lift_point(r, p_plane, x, bound); }
};

TEST(BoundedLiftTest, AnEdgeWithinTheBoundKeepsItsEndsImagesToTheBit) {
  const CornerReceiver c;
  const glm::dvec3 xa = c.r.p * 0.5 + glm::dvec3(0.05, 0.0, 0.0), xb = c.r.p * 0.5 + glm::dvec3(0.0, 0.07, 0.0);
  const LiftedPoint a = c.lift(xa), b = c.lift(xb);
  ASSERT_TRUE(a.bounded && b.bounded);
  glm::dvec2 ya, yb;
  ASSERT_TRUE(detail::bounded_edge(c.p_plane, a, b, c.bound, ya, yb));
  EXPECT_EQ(ya, detail::back_project(c.r, xa));
  EXPECT_EQ(yb, detail::back_project(c.r, xb));
}

TEST(BoundedLiftTest, AnEdgeBeyondTheBoundIsCutOnItsOwnLine) {
  const CornerReceiver c;
  // b barely in front of p's plane: its image is hundreds of light radii out.
  const glm::dvec3 xa = c.r.p * 0.5, xb = c.r.p + glm::dvec3(0.3, -0.3, 0.0) + 1e-3 * glm::normalize(-c.r.p);
  ASSERT_GT(c.ahead(xb), 0.0);
  const LiftedPoint a = c.lift(xa), b = c.lift(xb);
  ASSERT_TRUE(a.bounded);
  ASSERT_FALSE(b.bounded);
  glm::dvec2 ya, yb;
  ASSERT_TRUE(detail::bounded_edge(c.p_plane, a, b, c.bound, ya, yb));
  EXPECT_EQ(ya, a.at);
  // yb is where the image a.at -> b.at leaves the bound.
  EXPECT_NEAR(std::max(std::abs(yb.x) / c.bound.x, std::abs(yb.y) / c.bound.y), 1.0, 1e-9);
  const glm::dvec2 along = b.at - a.at, cut = yb - a.at;
  EXPECT_NEAR(detail::cross(along / glm::length(along), cut / glm::length(cut)), 0.0, 1e-9);
  EXPECT_GT(glm::dot(along, cut), 0.0);
}

TEST(BoundedLiftTest, AnEdgeCrossingPsPlaneRunsOutTowardsItsCrossingAndOnlyThere) {
  const CornerReceiver c;
  const glm::dvec3 xa = c.r.p * 0.6, xb = c.r.p + glm::dvec3(0.4, 0.1, 0.3);
  ASSERT_GT(c.ahead(xa), 0.0);
  ASSERT_LT(c.ahead(xb), 0.0);
  const LiftedPoint a = c.lift(xa), b = c.lift(xb);
  glm::dvec2 ya, yb;
  ASSERT_TRUE(detail::bounded_edge(c.p_plane, a, b, c.bound, ya, yb));
  EXPECT_EQ(ya, a.at);
  // The part in front of p: its points just before the crossing image far
  // out along the line the clipped edge follows.
  const double t = c.ahead(xa) / (c.ahead(xa) - c.ahead(xb));  // the crossing
  const glm::dvec2 near_crossing = detail::back_project(c.r, xa + (t - 1e-7) * (xb - xa));
  const glm::dvec2 to_crossing = glm::normalize(near_crossing - ya), cut = glm::normalize(yb - ya);
  EXPECT_NEAR(detail::cross(to_crossing, cut), 0.0, 1e-6);
  EXPECT_GT(glm::dot(to_crossing, cut), 0.0);
  // The plain back-projection lifts b through p to the other side.
  EXPECT_LT(glm::dot(glm::normalize(b.at - ya), cut), 0.0);
  // Wholly behind p: nothing.
  EXPECT_FALSE(detail::bounded_edge(c.p_plane, b, c.lift(xb + glm::dvec3(0.1, 0.0, 0.0)), c.bound, ya, yb));
}

TEST(BoundedLiftTest, ATexelAcrossPsPlaneKeepsOnlyItsPartInFront) {
  const CornerReceiver c;
  // A square in front of p, one corner moved behind p's plane.
  const glm::dvec3 o = c.r.p * 0.7;
  glm::dvec3 corners[4] = {o, o + glm::dvec3(0.1, 0.0, 0.0), o + glm::dvec3(0.1, 0.1, 0.0), o + glm::dvec3(0.0, 0.1, 0.0)};
  const auto in_plane = [&] {
    std::array<glm::dvec3, 4> x;
    for (size_t k = 0; k < 4; ++k) x[k] = c.r.to_plane(corners[k]);
    return x;
  };
  ClipPolygon front;
  detail::bounded_polygon(c.p_plane, in_plane(), c.bound, front);
  ASSERT_EQ(front.n, 4u);  // in front and within the bound: the four images
  for (size_t k = 0; k < 4; ++k) EXPECT_NEAR(glm::length(front.v[k] - detail::back_project(c.r, corners[k])), 0.0, 1e-12);
  corners[2] = c.r.p + glm::dvec3(0.4, 0.1, 0.3);
  ASSERT_LT(c.ahead(corners[2]), 0.0);
  ClipPolygon crossing;
  detail::bounded_polygon(c.p_plane, in_plane(), c.bound, crossing);
  ASSERT_GE(crossing.n, 4u);
  for (size_t k = 0; k < crossing.n; ++k) {
    EXPECT_LE(std::abs(crossing.v[k].x), c.bound.x * (1.0 + 1e-12));
    EXPECT_LE(std::abs(crossing.v[k].y), c.bound.y * (1.0 + 1e-12));
  }
  // Convex and counter-clockwise as the texel's image is.
  EXPECT_GT(signed_area(crossing.span()) * signed_area(front.span()), 0.0);
  for (size_t k = 0; k < crossing.n; ++k) {
    const glm::dvec2 u = crossing.v[k], v = crossing.v[(k + 1) % crossing.n], w = crossing.v[(k + 2) % crossing.n];
    EXPECT_GE(detail::cross(v - u, w - v) * signed_area(front.span()), -1e-9);
  }
}

// A ledge in the map's corner beyond p, just above p's floor: the part
// nearer p' lies between p and the light, the part further out behind p's
// plane parallel to the disk, though closer to the light along the map's
// axis and above the floor (it passes the depth and tangent-plane tests).
// As the ledge rises, its contour's vertices cross p's plane one by one.
// The visibility must change continuously: a vertex just in front of the
// plane lifts far out along its ray from p, one just behind it lifts
// nowhere (its edge runs out towards the crossing), where a plain
// back-projection jumps to the mirror image through p.
struct Ledge {
  ShadowMapData sm;
  glm::dvec2 corner;  // ndc where the ledge starts
  explicit Ledge(const glm::dvec2& c) : corner(c) {
    sm.resolution = 256;
    sm.tan_half = 1.0f;
  }
  void set_depth(double z) {
    const int n = sm.resolution;
    sm.depth.assign(size_t(n) * size_t(n), std::numeric_limits<float>::infinity());
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        if ((i + 0.5) / n * 2.0 - 1.0 >= corner.x && (j + 0.5) / n * 2.0 - 1.0 >= corner.y)
          sm.depth[size_t(j) * size_t(n) + size_t(i)] = float(z);
  }
};

TEST(BoundedLiftTest, ALedgeRisingAcrossPsPlaneShadowsContinuously) {
  const CornerReceiver c;
  Receiver r = c.r;
  Ledge ledge(glm::dvec2(0.955, 0.955));  // p' is at 0.95
  r.bias = soft_shadow_bias(1.0, ledge.sm.tan_half, ledge.sm.resolution, -r.p.z);
  const auto behind = [&] {  // the ledge's samples behind p's plane, and all
    glm::ivec2 count(0);
    for (int j = 0; j < ledge.sm.resolution; ++j)
      for (int i = 0; i < ledge.sm.resolution; ++i)
        if (r.occluded_by(ledge.sm, i, j)) {
          count.x += c.ahead(ledge.sm.sample_position(i, j, ledge.sm.at(i, j))) < 0.0 ? 1 : 0;
          ++count.y;
        }
    return count;
  };
  // From a ledge wholly in front of p's plane to one mostly behind it, as
  // far as the depth test lets it pass (z_p - bias).
  const double z0 = 1.90, z1 = 1.98;
  ASSERT_LT(z1, -r.p.z - r.bias);
  ledge.set_depth(z0);
  const glm::ivec2 low = behind();
  ledge.set_depth(z1);
  const glm::ivec2 high = behind();
  ASSERT_EQ(low.x, 0);
  ASSERT_GT(high.x, high.y / 2);
  // A kernel that holds the whole ledge at every depth swept.
  const glm::dvec2 kernel(40.0);
  SsmResult k;
  k.cls = PixelClass::Penumbra;
  k.kernel_half = kernel;
  for (Integral integral : {Integral::Area, Integral::Weighted}) {
    double ssm_step = 0.0, gbp_step = 0.0, ssm_prev = -1.0, gbp_prev = -1.0, ssm_min = 1.0;
    for (int s = 0; s <= 4000; ++s) {
      ledge.set_depth(z0 + (z1 - z0) * s / 4000.0);
      const double ssm = contour_visibility(ledge.sm, c.light, r, kernel, 0.0f, integral);
      const double gbp = gbp06_visibility(ledge.sm, c.light, r, integral, k);
      if (s > 0) {
        ssm_step = std::max(ssm_step, std::abs(ssm - ssm_prev));
        gbp_step = std::max(gbp_step, std::abs(gbp - gbp_prev));
      }
      ssm_prev = ssm;
      gbp_prev = gbp;
      ssm_min = std::min(ssm_min, ssm);
    }
    EXPECT_LT(ssm_min, 0.9) << int(integral);  // the ledge does shadow p
    // Steps of 2e-5 m: a plain back-projection jumps by 0.45 (SSM) and 1.0 (GBP06).
    EXPECT_LT(ssm_step, 0.01) << int(integral);
    EXPECT_LT(gbp_step, 0.01) << int(integral);
  }
}

}  // namespace
}  // namespace assm
