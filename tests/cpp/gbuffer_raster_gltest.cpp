// The G-buffer rasterised on the cores (cpu/gbuffer_raster.h) against GL's
// (needs EGL): the same surfaces at the same pixels with the same
// positions, normals and albedo, but for pixels whose centre lies within
// GL's rounding of an edge and GL's 16-bit rounding of the normals; the
// same G-buffer on any thread count.
#include "core/primitives.h"
#include "cpu/gbuffer_raster.h"
#include "gl_test_scene.h"
#include "render/renderer.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace assm;

class GBufferRasterGLTest : public test::DeviceTest {};

// A floor reaching behind the perspective camera (clipped by its near
// plane), a smooth sphere, a mirrored tilted square seen from both sides,
// a square of two materials and one that casts no shadow.
Scene surfaces() {
  Scene s;
  s.set_materials({{.albedo = {0.8f, 0.8f, 0.8f}}, {.albedo = {0.2f, 0.5f, 0.9f}}});
  s.add_instance({.mesh = s.add_mesh(test::square(20.0f, 0.0f))});
  s.add_instance({.mesh = s.add_mesh(uv_sphere_mesh({-0.5f, 0.4f, 0.45f}, 0.3f))});
  const uint32_t tilted = s.add_mesh(test::square(0.8f, 0.0f));
  const glm::mat4 at = glm::translate(glm::mat4(1.0f), {0.4f, -0.3f, 0.5f});
  s.add_instance({.mesh = tilted, .world = glm::scale(glm::rotate(at, 1.2f, glm::vec3(1, 1, 0)), {-1, 1, 1})});
  Mesh two = test::square(0.5f, 0.05f, -0.6f, -0.6f);
  two.material_indices.assign(two.triangles.size(), 0u);
  two.material_indices.back() = 1u;
  s.add_instance({.mesh = s.add_mesh(std::move(two))});
  s.add_instance({.mesh = s.add_mesh(test::square(0.4f, 0.9f, 0.6f, 0.6f)), .cast_shadow = false});
  s.add_light(test::area_light(1.0f, 3.0f, 100.0f));
  return s;
}

Camera perspective(uint32_t w, uint32_t h) {
  Camera c;
  c.view = glm::lookAt(glm::vec3(2.2f, -1.8f, 0.9f), glm::vec3(0.0f, 0.0f, 0.3f), glm::vec3(0, 0, 1));
  c.projection = glm::perspective(0.9f, float(w) / float(h), 0.1f, 50.0f);
  c.width = w;
  c.height = h;
  return c;
}

struct Compared {
  size_t covered = 0, coverage = 0, position = 0, normal = 0, colour = 0;
};

// The CPU backend's images with GL's G-buffer and maps against the cores'.
Compared compare(render::Device& device, const Scene& scene, const Camera& camera) {
  render::RenderSettings rs{.method = render::Method::Hard, .shadow_map_size = 1024};
  rs.device = render::Backend::Cpu;
  rs.want_normal = rs.want_position = true;
  rs.raster_device = render::Backend::Gpu;
  const render::RenderResult gl = device.render(scene, camera, rs);
  rs.raster_device = render::Backend::Cpu;
  const render::RenderResult cores = device.render(scene, camera, rs);
  EXPECT_EQ(gl.raster_backend, render::Backend::Gpu);
  EXPECT_EQ(cores.raster_backend, render::Backend::Cpu);
  Compared c;
  const size_t n = size_t(camera.width) * size_t(camera.height);
  for (size_t i = 0; i < n; ++i) {
    const bool a = gl.combined[4 * i + 3] > 0.0f, b = cores.combined[4 * i + 3] > 0.0f;
    c.covered += a;
    c.coverage += a != b;
    if (!a || !b) continue;
    float dp = 0.0f, dn = 0.0f, dc = 0.0f;
    for (size_t k = 0; k < 3; ++k) {
      dp = std::max(dp, std::abs(gl.position[3 * i + k] - cores.position[3 * i + k]));
      dn = std::max(dn, std::abs(gl.normal[3 * i + k] - cores.normal[3 * i + k]));
      const float x = gl.combined[4 * i + k], y = cores.combined[4 * i + k];
      dc = std::max(dc, std::abs(x - y) / std::max(std::abs(x), 1e-3f));
    }
    c.position += dp > 1e-4f;  // another surface at this pixel (an edge between two) is no rounding
    c.normal += dn > 1e-3f;    // GL's RGBA16F rounds a unit normal by up to 4.9e-4
    c.colour += dc > 2e-3f;    // and the albedo by up to 2.4e-4 of itself
  }
  return c;
}

// Half the image covered, and coverage differing at no more than one in
// `coverage` of the covered pixels, positions and normals at one in
// `surfaces` (an edge between two surfaces, GL's rounding of the normals).
void expect_close(const Compared& c, size_t pixels, size_t coverage, size_t surfaces) {
  EXPECT_GT(c.covered, pixels / 2);
  EXPECT_LE(c.coverage, c.covered / coverage) << c.coverage << " of " << c.covered;
  EXPECT_LE(c.position, c.covered / surfaces) << c.position << " of " << c.covered;
  EXPECT_LE(c.normal, c.covered / surfaces) << c.normal << " of " << c.covered;
}

TEST_F(GBufferRasterGLTest, TheCoresRasteriseTheGBufferGLDoes) {
  const Scene scene = surfaces();
  for (const Camera& camera : {perspective(160, 120), test::top_camera(2.5f, 128)}) {
    const Compared c = compare(device, scene, camera);
    expect_close(c, size_t(camera.width) * size_t(camera.height), 2000, 500);
    // Shadow edges move where the cores' map covers a texel GL's does not.
    EXPECT_LE(c.colour, c.covered / 100) << c.colour << " of " << c.covered;
  }
}

// A mesh of more triangles than one batch of the rasteriser is drawn in
// several, each pixel keeping the nearest of all.
TEST_F(GBufferRasterGLTest, AMeshOfManyTrianglesIsDrawnInBatches) {
  Scene scene;
  scene.add_instance({.mesh = scene.add_mesh(test::square(20.0f, 0.0f))});
  const uint32_t sphere = scene.add_mesh(uv_sphere_mesh({0.0f, 0.0f, 0.3f}, 0.5f, 360, 120));
  ASSERT_GT(scene.mesh(sphere).triangles.size(), size_t(1) << 16);
  scene.add_instance({.mesh = sphere});
  scene.add_light(test::area_light(1.0f, 3.0f, 100.0f));
  expect_close(compare(device, scene, perspective(128, 96)), 128 * 96, 1000, 200);
}

// Many instances of small meshes, each a block of its own in the same
// batch (raster::Batches): each drawn where GL draws it.
TEST_F(GBufferRasterGLTest, ManySmallInstancesAreDrawnInSceneOrder) {
  Scene scene;
  scene.add_instance({.mesh = scene.add_mesh(test::square(20.0f, 0.0f))});
  const uint32_t tile = scene.add_mesh(test::square(0.08f, 0.0f));
  for (int i = 0; i < 30; ++i)
    for (int j = 0; j < 30; ++j) {
      const glm::vec3 at(-1.2f + 0.083f * float(i), -1.2f + 0.083f * float(j), 0.02f + 0.002f * float((i + j) % 7));
      scene.add_instance({.mesh = tile, .world = glm::rotate(glm::translate(glm::mat4(1.0f), at), 0.3f * float(i),
                                                             glm::vec3(0, 0, 1))});
    }
  scene.add_light(test::area_light(1.0f, 3.0f, 100.0f));
  expect_close(compare(device, scene, perspective(160, 120)), 160 * 120, 1000, 100);
}

// A mesh of two materials updated to one of more triangles: the cores'
// draw order (by material, kept while a mesh's version stands) follows.
TEST_F(GBufferRasterGLTest, AnUpdatedMeshIsDrawnInItsNewOrder) {
  Scene scene;
  scene.set_materials({{.albedo = {0.8f, 0.8f, 0.8f}}, {.albedo = {0.2f, 0.5f, 0.9f}}});
  scene.add_instance({.mesh = scene.add_mesh(test::square(20.0f, 0.0f))});
  Mesh two = test::square(0.6f, 0.1f);
  two.material_indices = {1u, 0u};
  const uint32_t id = scene.add_mesh(std::move(two));
  scene.add_instance({.mesh = id});
  scene.add_light(test::area_light(1.0f, 3.0f, 100.0f));
  expect_close(compare(device, scene, perspective(96, 72)), 96 * 72, 1000, 100);
  Mesh sphere = uv_sphere_mesh({0.0f, 0.0f, 0.4f}, 0.35f);
  sphere.material_indices.resize(sphere.triangles.size());
  for (size_t t = 0; t < sphere.triangles.size(); ++t) sphere.material_indices[t] = uint32_t(t % 3 == 0);
  scene.update_mesh(id, std::move(sphere));
  const Compared c = compare(device, scene, perspective(96, 72));
  expect_close(c, 96 * 72, 1000, 100);
  EXPECT_LE(c.colour, c.covered / 50) << c.colour << " of " << c.covered;
}

TEST(GBufferRasterTest, OneAndTwoThreadsGiveTheSameGBuffer) {
  const Scene scene = surfaces();
  const Camera camera = perspective(200, 150);
  cpu::GBuffer g[2];
  cpu::GBufferRaster raster;
  for (int t = 0; t < 2; ++t)
    raster.execute(scene, render::frame_params(camera), 200, 150, g[t], cpu::TileRunner(t + 1), FrameToken{});
  EXPECT_EQ(g[0].position, g[1].position);
  EXPECT_EQ(g[0].normal, g[1].normal);
  EXPECT_EQ(g[0].facet, g[1].facet);
  EXPECT_EQ(g[0].albedo, g[1].albedo);
  size_t covered = 0, blue = 0;
  for (size_t i = 0; i < g[0].pixels(); ++i) {
    covered += g[0].position[i].w > 0.0f;
    blue += g[0].albedo[i] == glm::vec4(0.2f, 0.5f, 0.9f, 1.0f);  // the second material, at full precision
  }
  EXPECT_GT(covered, g[0].pixels() / 2);
  EXPECT_GT(blue, 20u);
}

}  // namespace
