// Splitting area lights into parts (core/light_split.h, paper section 8).
#include "core/light_split.h"
#include "core/light_units.h"
#include "core/primitives.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

namespace {

using namespace assm;

Light rectangle(float sx, float sy) {
  Light l;
  l.type = LightType::Area;
  l.shape = AreaShape::Rectangle;
  l.size = sx;
  l.size_y = sy;
  l.power = 120.0f;
  // Scaled and turned: the parts follow the object's matrix.
  l.world = glm::scale(glm::rotate(glm::translate(glm::mat4(1.0f), {1, 2, 3}), 0.4f, glm::vec3(0, 0, 1)), {2, 1, 1});
  return l;
}

TEST(LightSplitTest, PartsTileTheLightWithItsRadiance) {
  const Light l = rectangle(1.0f, 0.6f);
  const auto parts = split_area_light(l, 3, 2);
  ASSERT_EQ(parts.size(), 6u);
  const glm::vec2 e = area_light_extent(l);
  float power = 0.0f;
  glm::vec3 centroid(0.0f);
  for (const Light& p : parts) {
    EXPECT_EQ(p.shape, AreaShape::Rectangle);
    const glm::vec2 pe = area_light_extent(p);
    EXPECT_NEAR(pe.x, e.x / 3.0f, 1e-5f);
    EXPECT_NEAR(pe.y, e.y / 2.0f, 1e-5f);
    EXPECT_NEAR(area_light_radiance(p.power, area_light_area(p)), area_light_radiance(l.power, area_light_area(l)),
                1e-4);
    power += p.power;
    centroid += glm::vec3(p.world[3]) / 6.0f;
  }
  EXPECT_NEAR(power, l.power, 1e-3f);
  EXPECT_NEAR(glm::length(centroid - glm::vec3(l.world[3])), 0.0f, 1e-5f);
  // The first part's centre: a sixth and a quarter of the sides from the
  // light's corner, along the light's scaled and turned axes.
  const glm::vec3 corner = glm::vec3(l.world * glm::vec4(-0.5f, -0.3f, 0.0f, 1.0f));
  const glm::vec3 first = glm::vec3(l.world * glm::vec4(-0.5f + 1.0f / 6.0f, -0.3f + 0.15f, 0.0f, 1.0f));
  EXPECT_NEAR(glm::length(glm::vec3(parts[0].world[3]) - first), 0.0f, 1e-5f);
  EXPECT_GT(glm::length(first - corner), 0.1f);
}

TEST(LightSplitTest, OnlySquaresAndRectanglesSplit) {
  Light disk = rectangle(1.0f, 1.0f);
  disk.shape = AreaShape::Disk;
  EXPECT_EQ(split_area_light(disk, 2, 2).size(), 1u);
  Light point;
  point.type = LightType::Point;
  EXPECT_EQ(split_area_light(point, 4, 4).size(), 1u);
  Light square = rectangle(1.0f, 5.0f);
  square.shape = AreaShape::Square;  // size_y unused
  const auto parts = split_area_light(square, 2, 2);
  ASSERT_EQ(parts.size(), 4u);
  EXPECT_NEAR(area_light_extent(parts[0]).y, 0.5f, 1e-5f);
  EXPECT_EQ(split_area_light(square, 9, 9).size(), size_t(kMaxLightSplit * kMaxLightSplit));
}

TEST(LightSplitTest, AutomaticSplitFollowsTheNearestOccluder) {
  // A 3 m light 2.8 m over a floor, looking down.
  Light l;
  l.type = LightType::Area;
  l.shape = AreaShape::Square;
  l.size = 3.0f;
  l.world = glm::translate(glm::mat4(1.0f), {0, 0, 2.8f});
  Scene s;
  s.add_instance({.mesh = s.add_mesh(square_mesh(10.0f, 0.0f))});
  ShadowFrustum f = fit_shadow_frustum(l, s.bounds());
  // Only the floor, 2.8 m away: 3 / 2.8 rad, two parts per axis.
  EXPECT_EQ(automatic_split(l, f, s), glm::ivec2(2, 2));
  // An occluder 1.2 m under the light: 3 / 1.2 = 2.5 rad, three parts.
  s.add_instance({.mesh = s.add_mesh(square_mesh(0.5f, 1.6f))});
  f = fit_shadow_frustum(l, s.bounds());
  EXPECT_EQ(automatic_split(l, f, s), glm::ivec2(3, 3));
  // One 0.9 m under it: 3 / 0.9 = 3.3 rad would take four, held at three.
  s.add_instance({.mesh = s.add_mesh(square_mesh(0.5f, 1.9f))});
  f = fit_shadow_frustum(l, s.bounds());
  EXPECT_EQ(automatic_split(l, f, s), glm::ivec2(kMaxAutomaticSplit, kMaxAutomaticSplit));
  // A small light needs none.
  l.size = 0.5f;
  EXPECT_EQ(automatic_split(l, fit_shadow_frustum(l, s.bounds()), s), glm::ivec2(1, 1));
}

}  // namespace
