// The shadow map rasterised on the cores (cpu/map_raster.h) against GL's
// (needs EGL): the same casters at the same texels with the same depths,
// but for texels whose centre lies within GL's rounding of an edge; the
// same map on any thread count.
#include "core/primitives.h"
#include "cpu/map_raster.h"
#include "gl_test_scene.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace assm;

class MapRasterGLTest : public test::DeviceTest {};

// A floor wider than any map, a tilted square above it and a sphere: large
// triangles clipped by the map, small ones, both windings.
Scene casters() {
  Scene s;
  s.add_instance({.mesh = s.add_mesh(test::square(20.0f, 0.0f))});
  const uint32_t tilted = s.add_mesh(test::square(0.8f, 0.0f));
  const glm::mat4 at = glm::translate(glm::mat4(1.0f), {0.4f, -0.3f, 0.7f});
  s.add_instance({.mesh = tilted, .world = glm::rotate(at, 0.6f, glm::vec3(1, 1, 0))});
  s.add_instance({.mesh = s.add_mesh(uv_sphere_mesh({-0.5f, 0.4f, 0.45f}, 0.3f))});
  s.add_instance({.mesh = s.add_mesh(test::square(0.5f, 1.2f, 0.9f, 0.9f)), .cast_shadow = false});
  return s;
}

std::vector<Light> lights() {
  Light spot;
  spot.type = LightType::Spot;
  spot.radius = 0.1f;
  spot.spot_size = 1.2f;
  spot.world = glm::translate(glm::mat4(1.0f), {0.3f, 0.2f, 3.0f});
  Light point = spot;
  point.type = LightType::Point;
  Light sun;
  sun.type = LightType::Sun;
  sun.angle = 0.05f;
  sun.world = glm::rotate(glm::mat4(1.0f), 0.4f, glm::vec3(1, 0.3f, 0));
  return {test::area_light(1.5f, 3.0f, 100.0f), spot, point, sun};
}

TEST_F(MapRasterGLTest, TheCoresRasteriseTheMapGLDoes) {
  const cpu::TileRunner run(2);
  for (const Light& light : lights()) {
    Scene scene = casters();
    scene.add_light(light);
    render::RenderSettings rs{.method = render::Method::Hard, .shadow_map_size = 512};
    rs.device = render::Backend::Cpu;
    rs.raster_device = render::Backend::Gpu;  // GL's map, read back
    rs.capture_light = 0;
    const render::RenderResult r = device.render(scene, test::top_camera(3.0f, 64), rs);
    ASSERT_EQ(r.captured.resolution, 512) << int(light.type);
    ASSERT_EQ(r.raster_backend, render::Backend::Gpu);
    std::vector<float> cpu;
    cpu::ShadowMapRaster().execute(scene, r.captured.params, 512, cpu, run, FrameToken{});
    ASSERT_EQ(cpu.size(), r.captured.shadow_map.size());
    size_t covered = 0, coverage_differs = 0, depth_differs = 0;
    float worst = 0.0f;
    for (size_t i = 0; i < cpu.size(); ++i) {
      const float g = r.captured.shadow_map[i], c = cpu[i];
      covered += std::isfinite(g);
      if (std::isfinite(g) != std::isfinite(c)) {
        ++coverage_differs;
        continue;
      }
      if (!std::isfinite(g)) continue;
      const float rel = std::abs(c - g) / g;
      worst = std::max(worst, rel);
      // Another caster at this texel (an edge between two) is no rounding.
      depth_differs += rel > 1e-5f;
    }
    EXPECT_GT(covered, cpu.size() / 4) << int(light.type);
    EXPECT_LE(coverage_differs, covered / 2000) << int(light.type) << ": " << coverage_differs << " of " << covered;
    EXPECT_LE(depth_differs, covered / 1000) << int(light.type) << ": " << depth_differs << " of " << covered
                                             << ", worst relative " << worst;
    // The renderer's own (raster_device CPU) is that map.
    rs.raster_device = render::Backend::Cpu;
    const render::RenderResult own = device.render(scene, test::top_camera(3.0f, 64), rs);
    EXPECT_EQ(own.raster_backend, render::Backend::Cpu);
    EXPECT_EQ(own.captured.shadow_map, cpu) << int(light.type);
    std::vector<float> one;
    cpu::ShadowMapRaster().execute(scene, r.captured.params, 512, one, cpu::TileRunner(1), FrameToken{});
    EXPECT_EQ(one, cpu) << "the thread count changed the map";
  }
}

// A mesh of more triangles than one batch of the rasteriser (cpu/map_raster.cpp)
// is drawn in several: the same map as GL's.
TEST_F(MapRasterGLTest, AMeshOfManyTrianglesIsDrawnInBatches) {
  Scene scene;
  scene.add_instance({.mesh = scene.add_mesh(test::square(20.0f, 0.0f))});
  const uint32_t sphere = scene.add_mesh(uv_sphere_mesh({0.0f, 0.0f, 0.6f}, 0.5f, 360, 120));
  ASSERT_GT(scene.mesh(sphere).triangles.size(), size_t(1) << 16);
  scene.add_instance({.mesh = sphere});
  scene.add_light(test::area_light(1.5f, 3.0f, 100.0f));
  render::RenderSettings rs{.method = render::Method::Hard, .shadow_map_size = 512};
  rs.raster_device = render::Backend::Gpu;
  rs.capture_light = 0;
  const render::RenderResult r = device.render(scene, test::top_camera(3.0f, 32), rs);
  std::vector<float> cpu;
  cpu::ShadowMapRaster().execute(scene, r.captured.params, 512, cpu, cpu::TileRunner(2), FrameToken{});
  ASSERT_EQ(cpu.size(), r.captured.shadow_map.size());
  size_t covered = 0, differs = 0;
  for (size_t i = 0; i < cpu.size(); ++i) {
    const float g = r.captured.shadow_map[i], c = cpu[i];
    covered += std::isfinite(g);
    differs += std::isfinite(g) != std::isfinite(c) || (std::isfinite(g) && std::abs(c - g) > 1e-5f * g);
  }
  EXPECT_GT(covered, cpu.size() / 4);
  EXPECT_LE(differs, covered / 500) << differs << " of " << covered;
}

// Both backends read one map wherever it is rasterised: GL's read back by
// the CPU backend, or the cores' uploaded by the GPU backend.
TEST_F(MapRasterGLTest, BothBackendsReadTheSameMapFromEitherDevice) {
  Scene scene = casters();
  scene.add_light(test::area_light(1.5f, 3.0f, 100.0f));
  for (const render::Backend maps : {render::Backend::Gpu, render::Backend::Cpu}) {
    std::vector<float> v[2];
    for (const render::Backend backend : {render::Backend::Cpu, render::Backend::Gpu}) {
      render::RenderSettings rs{.method = render::Method::Ssm, .shadow_map_size = 256};
      rs.device = backend;
      rs.raster_device = maps;
      rs.light_split = 1;
      const render::RenderResult r = device.render(scene, test::top_camera(3.0f, 48), rs);
      EXPECT_EQ(r.backend, backend);
      EXPECT_EQ(r.raster_backend, maps);
      v[backend == render::Backend::Gpu] = r.visibility;
    }
    ASSERT_EQ(v[0].size(), v[1].size());
    float worst = 0.0f;
    for (size_t i = 0; i < v[0].size(); ++i) worst = std::max(worst, std::abs(v[0][i] - v[1][i]));
    EXPECT_LE(worst, 1e-4f) << "maps on " << render::to_string(maps);
  }
}

}  // namespace
