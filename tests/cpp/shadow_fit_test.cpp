// Fitting shadow maps to the camera's receivers (core/shadow_fit.h), against
// brute force and hand-computed reaches.
#include "core/primitives.h"
#include "core/shadow_fit.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace {

using namespace assm;

// The smallest depth among a dense grid of the box's points inside the
// window and the depth range (an upper bound of the true minimum).
float brute_nearest(const glm::mat4& m, const Bounds& b, glm::vec2 lo, glm::vec2 hi, bool ortho, float z_near,
                    float z_far, int n) {
  float best = std::numeric_limits<float>::infinity();
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      for (int k = 0; k <= n; ++k) {
        const glm::vec3 u(float(i) / float(n), float(j) / float(n), float(k) / float(n));
        const glm::vec3 q(m * glm::vec4(b.lo + u * (b.hi - b.lo), 1.0f));
        const float d = -q.z;
        if (d < z_near || d > z_far) continue;
        const glm::vec2 c = ortho ? glm::vec2(q) : glm::vec2(q) / d;
        if (c.x < lo.x || c.y < lo.y || c.x > hi.x || c.y > hi.y) continue;
        best = std::min(best, d);
      }
  return best;
}

TEST(ShadowFitTest, NearestDepthInWindowMatchesBruteForce) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  int compared = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const bool ortho = trial % 3 == 0;
    Bounds b;
    b.lo = glm::vec3(u(rng), u(rng), u(rng));
    b.hi = b.lo + glm::vec3(0.1f + std::abs(u(rng)), 0.1f + std::abs(u(rng)), trial % 5 == 0 ? 0.0f : 0.1f + std::abs(u(rng)));
    glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(u(rng), u(rng), -4.0f + 2.0f * u(rng)));
    m = glm::rotate(m, 3.0f * u(rng), glm::normalize(glm::vec3(u(rng), u(rng), u(rng)) + glm::vec3(0, 0, 0.01f)));
    m = glm::scale(m, glm::vec3(1.0f + 0.5f * u(rng), 1.0f + 0.5f * u(rng), 1.0f + 0.5f * u(rng)));
    const glm::vec2 c(0.3f * u(rng), 0.3f * u(rng)), half(0.05f + 0.3f * std::abs(u(rng)));
    const glm::vec2 lo = (c - half) * (ortho ? 4.0f : 1.0f), hi = (c + half) * (ortho ? 4.0f : 1.0f);
    const float got = nearest_depth_in_window(m, b, lo, hi, ortho, 0.5f, 20.0f);
    const float brute = brute_nearest(m, b, lo, hi, ortho, 0.5f, 20.0f, 40);
    if (std::isinf(brute)) continue;  // (a thin sliver inside may be missed by the grid)
    ++compared;
    // A lower bound, and a tight one: within the grid's spacing.
    const float spacing = 2.0f * glm::length(b.hi - b.lo) * 1.5f / 40.0f;
    EXPECT_LE(got, brute + 1e-4f) << "trial " << trial;
    EXPECT_GE(got, brute - spacing) << "trial " << trial;
  }
  EXPECT_GT(compared, 100);
}

TEST(ShadowFitTest, NearestDepthIsInfiniteOutsideTheWindow) {
  Bounds b{{-0.1f, -0.1f, -0.1f}, {0.1f, 0.1f, 0.1f}};
  const glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(2.0f, 0.0f, -2.0f));  // image x = 1
  EXPECT_TRUE(std::isinf(nearest_depth_in_window(m, b, {-0.5f, -0.5f}, {0.5f, 0.5f}, false, 0.1f, 10.0f)));
  EXPECT_NEAR(nearest_depth_in_window(m, b, {0.5f, -0.5f}, {1.5f, 0.5f}, false, 0.1f, 10.0f), 1.9f, 1e-4f);
  // Behind the depth range: none.
  EXPECT_TRUE(std::isinf(nearest_depth_in_window(m, b, {0.5f, -0.5f}, {1.5f, 0.5f}, false, 0.1f, 1.5f)));
}

TEST(ShadowFitTest, OccluderReachFollowsSimilarTriangles) {
  // A receiver at depth 10 under a light of half-width 1: an occluder at
  // depth 2 on the ray to the light's border is at x = 1 (image 0.5), the
  // receiver's own image coordinate being 0.1: reach 0.4 = 1 (1/2 - 1/10).
  EXPECT_FLOAT_EQ(occluder_reach({1.0f, 0.5f}, 2.0f, 10.0f, false).x, 0.4f);
  EXPECT_FLOAT_EQ(occluder_reach({1.0f, 0.5f}, 2.0f, 10.0f, false).y, 0.2f);
  EXPECT_FLOAT_EQ(occluder_reach({0.01f, 0.01f}, 2.0f, 10.0f, true).x, 0.08f);  // sun: tan (d - z)
  EXPECT_EQ(occluder_reach({1.0f, 1.0f}, 12.0f, 10.0f, false).x, 0.0f);        // behind every receiver
}

class FitToReceiversTest : public ::testing::Test {
 protected:
  // A light 10 m above a floor, looking down; the scene-wide map is wide.
  ShadowFrustum scene_fit() const {
    ShadowFrustum f;
    f.valid = true;
    f.view = glm::lookAt(glm::vec3(0, 0, 10), glm::vec3(0, 0, 0), glm::vec3(0, 1, 0));
    f.z_near = 0.01f;
    f.z_far = 11.0f;
    f.half_extent = 3.0f;
    f.projection = glm::frustum(-0.03f, 0.03f, -0.03f, 0.03f, 0.01f, 11.0f);
    return f;
  }
  ReceiverWindow window() const {
    ReceiverWindow w;
    w.lo = glm::vec2(-0.1f);
    w.hi = glm::vec2(0.1f);
    w.depth_max = 10.0f;
    return w;
  }
};

TEST_F(FitToReceiversTest, ShrinksToTheReceiversWithoutNearOccluders) {
  Scene s;
  s.add_instance({.mesh = s.add_mesh(square_mesh(60.0f, 0.0f, 0, 0))});  // the floor, at depth 10
  const ShadowFrustum f = fit_to_receivers(scene_fit(), window(), s, {1.0f, 1.0f});
  // The floor's own points near the window are at depth 10: no reach.
  EXPECT_NEAR(f.half_extent, 0.101f, 1e-3f);
  EXPECT_NEAR(f.projection[0][0], 1.0f / f.half_extent, 1e-3f);
  // Hard shadows: the receivers alone.
  EXPECT_NEAR(fit_to_receivers(scene_fit(), window(), s, {0.0f, 0.0f}).half_extent, 0.101f, 1e-3f);
}

TEST_F(FitToReceiversTest, KeepsAnOccluderThatCanShadowTheReceivers) {
  Scene s;
  s.add_instance({.mesh = s.add_mesh(square_mesh(60.0f, 0.0f, 0, 0))});
  // A small occluder 8 m above the floor (depth 2) at x = 0.9 (image 0.45):
  // the light's border at x = 1 sees it in front of receivers at image 0.1
  // (reach 0.4: image up to 0.5), so it must stay in the map.
  s.add_instance({.mesh = s.add_mesh(square_mesh(0.1f, 8.0f, 0.9f, 0.0f))});
  const ShadowFrustum f = fit_to_receivers(scene_fit(), window(), s, {1.0f, 1.0f});
  EXPECT_GE(f.half_extent, 0.475f);
  EXPECT_LT(f.half_extent, 0.6f);
  // A smaller light's border cannot bring it in front of them (reach 0.1
  // (1/2 - 1/10) = 0.04 < 0.35): back to the receivers alone.
  EXPECT_NEAR(fit_to_receivers(scene_fit(), window(), s, {0.1f, 0.1f}).half_extent, 0.101f, 1e-3f);
}

TEST_F(FitToReceiversTest, NeverGrowsAndLeavesEmptyWindowsAndCubeFaces) {
  Scene s;
  s.add_instance({.mesh = s.add_mesh(square_mesh(60.0f, 9.99f, 0, 0))});  // right under the light
  EXPECT_EQ(fit_to_receivers(scene_fit(), window(), s, {1.0f, 1.0f}).half_extent, 3.0f);
  EXPECT_EQ(fit_to_receivers(scene_fit(), ReceiverWindow{}, s, {1.0f, 1.0f}).half_extent, 3.0f);
  ShadowFrustum cube = scene_fit();
  cube.cube_face = 2;
  EXPECT_EQ(fit_to_receivers(cube, window(), s, {0.0f, 0.0f}).half_extent, 3.0f);
}

TEST_F(FitToReceiversTest, OrthographicMapsAreRecentred) {
  ShadowFrustum f = scene_fit();
  f.orthographic = true;
  f.half_extent = 20.0f;
  f.projection = glm::ortho(-20.0f, 20.0f, -20.0f, 20.0f, 1.0f, 30.0f);
  ReceiverWindow w;
  w.lo = {2.0f, -1.0f};
  w.hi = {4.0f, 1.0f};
  w.depth_max = 10.0f;
  Scene s;
  s.add_instance({.mesh = s.add_mesh(square_mesh(60.0f, 0.0f, 0, 0))});
  const ShadowFrustum g = fit_to_receivers(f, w, s, {0.0f, 0.0f});
  EXPECT_NEAR(g.half_extent, 1.01f, 1e-4f);
  // The window's centre (3, 0) is the new map's centre.
  const glm::vec4 c = g.projection * g.view * glm::vec4(3.0f, 0.0f, 0.0f, 1.0f);
  EXPECT_NEAR(c.x, 0.0f, 1e-5f);
  EXPECT_NEAR(c.y, 0.0f, 1e-5f);
  EXPECT_FLOAT_EQ(g.projection[2][2], f.projection[2][2]);  // same depth range
}

}  // namespace
