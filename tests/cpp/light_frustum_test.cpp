// Shadow frusta of section 3 (no GL needed).
#include "core/light_frustum.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

namespace {

assm::Bounds box(glm::vec3 lo, glm::vec3 hi) {
  assm::Bounds b;
  b.extend(lo);
  b.extend(hi);
  return b;
}

TEST(LightFrustumTest, AreaLightFrustumIsParallelToTheLightAndCoversTheScene) {
  assm::Light l;
  l.type = assm::LightType::Area;
  // A light 3 m up, tilted 20 degrees about X, shining down its -Z.
  l.world = glm::rotate(glm::translate(glm::mat4(1.0f), {0.5f, 0, 3}), glm::radians(20.0f), {1, 0, 0});
  const assm::Bounds b = box({-2, -2, 0}, {2, 2, 1});
  const auto f = assm::fit_shadow_frustum(l, b);
  ASSERT_TRUE(f.valid);
  EXPECT_FALSE(f.orthographic);
  // The frustum's axis is the light's normal: the near plane is parallel.
  const glm::vec3 axis = glm::normalize(glm::vec3(glm::inverse(f.view)[2]));
  EXPECT_NEAR(glm::dot(axis, glm::normalize(glm::vec3(l.world[2]))), 1.0f, 1e-5f);
  for (int c = 0; c < 8; ++c) {
    const glm::vec3 w((c & 1) ? 2.f : -2.f, (c & 2) ? 2.f : -2.f, (c & 4) ? 1.f : 0.f);
    const glm::vec4 clip = f.projection * f.view * glm::vec4(w, 1);
    EXPECT_LE(std::abs(clip.x / clip.w), 1.0f) << c;
    EXPECT_LE(std::abs(clip.y / clip.w), 1.0f) << c;
    EXPECT_LE(std::abs(clip.z / clip.w), 1.0f) << c;
  }
}

TEST(LightFrustumTest, LinearDepthIsDistanceToTheLightPlane) {
  assm::Light l;
  l.type = assm::LightType::Area;
  l.world = glm::translate(glm::mat4(1.0f), {0, 0, 4});
  const auto f = assm::fit_shadow_frustum(l, box({-1, -1, 0}, {1, 1, 1}));
  ASSERT_TRUE(f.valid);
  EXPECT_NEAR(-(f.view * glm::vec4(0.3f, -0.7f, 1.0f, 1)).z, 3.0f, 1e-5f);
  // Perspective texel: w_n / r at z_n grows linearly with depth.
  EXPECT_NEAR(assm::shadow_texel_size(f, 1000, 2.0f), 2.0f * 2.0f * f.half_extent / 1000.0f, 1e-7f);
}

TEST(LightFrustumTest, SceneBehindTheLightGivesNoFrustum) {
  assm::Light l;
  l.type = assm::LightType::Area;
  l.world = glm::translate(glm::mat4(1.0f), {0, 0, -5});  // shines down, scene above
  EXPECT_FALSE(assm::fit_shadow_frustum(l, box({-1, -1, 0}, {1, 1, 1})).valid);
}

TEST(LightFrustumTest, SunIsOrthographicAndCoversTheScene) {
  assm::Light l;
  l.type = assm::LightType::Sun;
  l.world = glm::rotate(glm::mat4(1.0f), glm::radians(40.0f), {0, 1, 0});
  const assm::Bounds b = box({-3, -1, 0}, {3, 1, 2});
  const auto f = assm::fit_shadow_frustum(l, b);
  ASSERT_TRUE(f.valid);
  EXPECT_TRUE(f.orthographic);
  for (int c = 0; c < 8; ++c) {
    const glm::vec3 w((c & 1) ? 3.f : -3.f, (c & 2) ? 1.f : -1.f, (c & 4) ? 2.f : 0.f);
    const glm::vec4 clip = f.projection * f.view * glm::vec4(w, 1);
    EXPECT_LE(std::abs(clip.x), 1.0f);
    EXPECT_LE(std::abs(clip.y), 1.0f);
    EXPECT_LE(std::abs(clip.z), 1.0f);
  }
}

}  // namespace

TEST(LightFrustumTest, SunMapCoversWhatTheCameraSees) {
  // A 100 m ground, a camera looking at a 4 m patch of it: the sun's map
  // narrows to that patch across its direction and keeps the whole depth.
  assm::Light sun;
  sun.type = assm::LightType::Sun;
  sun.world = glm::mat4(1.0f);  // shining down -Z
  const assm::Bounds ground = box({-50, -50, 0}, {50, 50, 2});
  assm::Camera cam;
  cam.view = glm::lookAt(glm::vec3(10, 10, 5), glm::vec3(10, 10, 0), glm::vec3(0, 1, 0));
  cam.projection = glm::ortho(-2.0f, 2.0f, -2.0f, 2.0f, 0.1f, 10.0f);
  cam.width = cam.height = 64;
  const auto wide = assm::fit_shadow_frustum(sun, ground);
  const auto fitted = assm::fit_shadow_frustum(sun, ground, &cam);
  ASSERT_TRUE(fitted.valid && fitted.orthographic);
  EXPECT_GT(wide.half_extent, 50.0f);
  EXPECT_NEAR(fitted.half_extent, 2.0f * 1.01f, 0.05f);
  EXPECT_EQ(fitted.z_far, wide.z_far);
  // The patch's centre maps to the map's centre.
  const glm::vec4 c = fitted.projection * fitted.view * glm::vec4(10, 10, 0, 1);
  EXPECT_NEAR(c.x / c.w, 0.0f, 1e-3f);
  EXPECT_NEAR(c.y / c.w, 0.0f, 1e-3f);
}

