// Blender light units to radiance, as Cycles converts them (no GL needed).
#include "core/light_units.h"
#include "core/polygon_irradiance.h"

#include <gtest/gtest.h>

#include <numbers>
#include <vector>

namespace {

TEST(LightUnitsTest, AreaLightRadianceIsQuarterPowerOverArea) {
  EXPECT_DOUBLE_EQ(assm::area_light_radiance(100.0, 1.0), 25.0);
  EXPECT_DOUBLE_EQ(assm::area_light_radiance(100.0, 4.0), 6.25);
  EXPECT_DOUBLE_EQ(assm::area_light_radiance(100.0, 0.0), 0.0);
}

TEST(LightUnitsTest, PointIntensityIsPowerOverFourPi) {
  EXPECT_DOUBLE_EQ(assm::point_light_intensity(4.0 * std::numbers::pi), 1.0);
}

TEST(LightUnitsTest, SunStrengthIsIrradiance) { EXPECT_DOUBLE_EQ(assm::sun_irradiance(3.0), 3.0); }

// Values read off Cycles 3.4 renders of a white Lambert plane (64 spp,
// max_bounces 0, 0.01 px filter): pixel = irradiance / pi. The renders are
// redone by tests/blender/test_cycles_units.py; these are the numbers seen.
TEST(LightUnitsTest, MatchesCyclesMeasurements) {
  // 1 m square area light, 100 W, 2 m above the plane: Cycles pixel 1.8318.
  const std::vector<glm::dvec3> quad = {{-0.5, -0.5, 2}, {0.5, -0.5, 2}, {0.5, 0.5, 2}, {-0.5, 0.5, 2}};
  const double e_area = assm::area_light_radiance(100.0, 1.0) *
                        assm::polygon_projected_solid_angle(quad, {0, 0, 0}, {0, 0, 1});
  EXPECT_NEAR(e_area / std::numbers::pi, 1.8318, 0.01);
  // 100 W point light 2 m above: Cycles pixel 0.63168.
  EXPECT_NEAR(assm::point_light_intensity(100.0) / 4.0 / std::numbers::pi, 0.63168, 0.005);
  // Sun of strength 3: Cycles pixel 0.95493.
  EXPECT_NEAR(assm::sun_irradiance(3.0) / std::numbers::pi, 0.95493, 0.001);
}

}  // namespace
