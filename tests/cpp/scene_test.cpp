// Scene validation (no GL needed): bad input throws and changes nothing.
#include "core/scene.h"

#include <gtest/gtest.h>

#include <limits>

namespace {

const std::vector<float> kTriangle = {0, 0, 0, 1, 0, 0, 0, 1, 0};

TEST(SceneTest, MeshIndicesOutOfRangeAreRejected) {
  const std::vector<uint32_t> tris = {0, 1, 3};
  EXPECT_THROW(assm::make_mesh(kTriangle, tris, {}, {}), std::invalid_argument);
}

TEST(SceneTest, NonFiniteVerticesAreRejected) {
  std::vector<float> p = kTriangle;
  p[4] = std::numeric_limits<float>::quiet_NaN();
  const std::vector<uint32_t> tris = {0, 1, 2};
  EXPECT_THROW(assm::make_mesh(p, tris, {}, {}), std::invalid_argument);
  p[4] = std::numeric_limits<float>::infinity();
  EXPECT_THROW(assm::make_mesh(p, tris, {}, {}), std::invalid_argument);
}

TEST(SceneTest, NormalsMustBePerCorner) {
  const std::vector<uint32_t> tris = {0, 1, 2};
  const std::vector<float> normals(6, 0.0f);
  EXPECT_THROW(assm::make_mesh(kTriangle, tris, normals, {}), std::invalid_argument);
}

TEST(SceneTest, BadReferencesAreReportedAtRender) {
  assm::Scene s;
  const std::vector<uint32_t> tris = {0, 1, 2};
  const std::vector<uint32_t> mats = {3};
  s.add_mesh(assm::make_mesh(kTriangle, tris, {}, mats));
  s.set_materials({assm::Material{}});
  EXPECT_THROW(s.check_references(), std::invalid_argument);
  EXPECT_THROW(s.add_instance({.mesh = 7}), std::invalid_argument);
  EXPECT_EQ(s.instances().size(), 0u);
}

TEST(SceneTest, ZeroSizeAreaLightIsRejectedAndNothingChanges) {
  assm::Scene s;
  assm::Light l;
  l.type = assm::LightType::Area;
  l.size = 0.0f;
  EXPECT_THROW(s.add_light(l), std::invalid_argument);
  EXPECT_EQ(s.lights().size(), 0u);
  l.size = 1.0f;
  l.world[0] = glm::vec4(0.0f);  // scaled flat along X
  EXPECT_THROW(s.add_light(l), std::invalid_argument);
  l.world = glm::mat4(1.0f);
  EXPECT_EQ(s.add_light(l), 0u);
}

TEST(SceneTest, CameraNeedsAResolutionAndFiniteMatrices) {
  assm::Camera c;
  EXPECT_THROW(assm::validate(c), std::invalid_argument);
  c.width = c.height = 4;
  EXPECT_NO_THROW(assm::validate(c));
  c.view[1][1] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(assm::validate(c), std::invalid_argument);
}

TEST(SceneTest, BoundsFollowInstances) {
  assm::Scene s;
  const std::vector<uint32_t> tris = {0, 1, 2};
  const uint32_t m = s.add_mesh(assm::make_mesh(kTriangle, tris, {}, {}));
  glm::mat4 w(1.0f);
  w[3] = glm::vec4(10, 0, 0, 1);
  s.add_instance({.mesh = m, .world = w});
  EXPECT_FLOAT_EQ(s.bounds().lo.x, 10.0f);
  EXPECT_FLOAT_EQ(s.bounds().hi.x, 11.0f);
}

}  // namespace
