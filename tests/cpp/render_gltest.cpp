// The render pipeline on llvmpipe against closed-form answers (needs EGL).
#include "gl/render_thread.h"
#include "gl_test_scene.h"
#include "render/device.h"
#include "render/light_params.h"
#include "render/shadow_map_pass.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>

#include <cmath>
#include <numbers>

namespace {

using namespace assm;

// Form factor of a parallel a x b rectangle seen from below its corner at
// height h (textbook closed form), times pi: the projected solid angle.
double corner_rectangle(double a, double b, double h) {
  const double A = a / h, B = b / h;
  return 0.5 * (A / std::sqrt(1 + A * A) * std::atan(B / std::sqrt(1 + A * A)) +
                B / std::sqrt(1 + B * B) * std::atan(A / std::sqrt(1 + B * B)));
}

class RenderGLTest : public test::DeviceTest {};

TEST_F(RenderGLTest, UnshadowedShadingMatchesTheClosedForm) {
  Scene s;
  s.add_instance({.mesh = s.add_mesh(test::square(20.0f, 0.0f))});
  s.set_materials({Material{glm::vec3(0.5f, 0.8f, 1.0f)}});
  const float side = 1.0f, height = 2.0f, power = 100.0f;
  s.add_light(test::area_light(side, height, power));
  const auto r = device.render(s, test::top_camera(4.0f, 64), {.method = render::Method::None});
  ASSERT_EQ(r.combined.size(), 64u * 64u * 4u);
  // Pixel (32, 32) is at (+1/32, -1/32) m: split the square at that point.
  const double x = 4.0 / 64 * 0.5, y = -4.0 / 64 * 0.5;
  const double h = 0.5 * side;
  const double psa = corner_rectangle(h - x, h - y, height) + corner_rectangle(h + x, h - y, height) +
                     corner_rectangle(h - x, h + y, height) + corner_rectangle(h + x, h + y, height);
  const double radiance = 0.25 * power / (side * side);
  const size_t i = (32 * 64 + 32) * 4;
  for (int c = 0; c < 3; ++c) {
    const double albedo = c == 0 ? 0.5 : c == 1 ? 0.8 : 1.0;
    EXPECT_NEAR(r.combined[i + size_t(c)], albedo / std::numbers::pi * radiance * psa, 1e-4 * radiance);
  }
  EXPECT_FLOAT_EQ(r.combined[i + 3], 1.0f);
  EXPECT_FLOAT_EQ(r.visibility[32 * 64 + 32], 1.0f);
  // Timer queries mean nothing on llvmpipe (driver_workarounds.h): none there.
  const auto& names = device.info().workarounds;
  if (std::find(names.begin(), names.end(), "llvmpipe-timer-query") != names.end()) {
    EXPECT_TRUE(r.gpu_ms.empty());
  } else {
    EXPECT_GT(r.gpu_ms.at("gbuffer"), 0.0);
  }
}

// One mesh of four quads whose triangles name three materials out of order:
// each quad is shaded with its own albedo (the G-buffer draws a mesh one
// material at a time), on both backends.
TEST_F(RenderGLTest, EachTriangleIsShadedWithItsMaterial) {
  Mesh m;
  for (int j = 0; j <= 2; ++j)
    for (int i = 0; i <= 2; ++i) m.positions.emplace_back(float(i - 1), float(j - 1), 0.0f);
  const uint32_t quad_material[4] = {1, 0, 2, 1};  // quads (0,0), (1,0), (0,1), (1,1)
  for (uint32_t q = 0; q < 4; ++q) {
    const uint32_t a = (q % 2) + 3 * (q / 2);
    m.triangles.push_back({a, a + 1, a + 4});
    m.triangles.push_back({a, a + 4, a + 3});
    m.material_indices.insert(m.material_indices.end(), 2, quad_material[q]);
  }
  Scene s;
  s.add_instance({.mesh = s.add_mesh(std::move(m))});
  const glm::vec3 albedo[3] = {{0.9f, 0.1f, 0.1f}, {0.1f, 0.9f, 0.1f}, {0.2f, 0.3f, 0.7f}};
  s.set_materials({Material{albedo[0]}, Material{albedo[1]}, Material{albedo[2]}});
  s.add_light(test::area_light(1.0f, 2.0f, 100.0f));
  for (const render::Backend b : {render::Backend::Gpu, render::Backend::Cpu}) {
    const auto r = device.render(s, test::top_camera(2.0f, 64), {.method = render::Method::None, .device = b});
    // Points of the quads symmetric about the centred light see it alike: each colour
    // over its albedo is the same irradiance.
    double irradiance = -1.0;
    for (uint32_t q = 0; q < 4; ++q) {
      const size_t px = q % 2 ? 48 : 15, py = q / 2 ? 15 : 48;  // rows from the top; centres +-0.516 m
      const size_t i = (py * 64 + px) * 4;
      for (int c = 0; c < 3; ++c) {
        const double e = r.combined[i + size_t(c)] / albedo[quad_material[q]][c];
        if (irradiance < 0.0) irradiance = e;
        EXPECT_NEAR(e, irradiance, 2e-3 * irradiance) << render::to_string(b) << " quad " << q << " channel " << c;
      }
    }
    EXPECT_GT(irradiance, 0.0);
  }
}

TEST_F(RenderGLTest, HardShadowOfAnOccluderFallsUnderIt) {
  Scene s;
  s.add_instance({.mesh = s.add_mesh(test::square(20.0f, 0.0f))});
  // A 1 m occluder at 0.5 m under a small light at 3 m: its umbra is about
  // 1 m wide; the image spans 4 m.
  s.add_instance({.mesh = s.add_mesh(test::square(1.0f, 0.5f)), .camera_visible = false});
  s.add_light(test::area_light(0.1f, 3.0f, 100.0f));
  const auto r = device.render(s, test::top_camera(4.0f, 64), {.method = render::Method::Hard,
                                                               .shadow_map_size = 512});
  EXPECT_EQ(r.visibility[32 * 64 + 32], 0.0f);
  EXPECT_EQ(r.combined[(32 * 64 + 32) * 4], 0.0f);
  EXPECT_EQ(r.visibility[2 * 64 + 2], 1.0f);  // a corner, far outside the shadow
  EXPECT_GT(r.combined[(2 * 64 + 2) * 4], 0.0f);
  // The shadow's extent matches similar triangles: half-width 0.5 * 3 / 2.5,
  // counted at pixel centres; the shadow map's discretisation may move the
  // border by up to one row of pixels.
  int shadowed = 0, expected = 0;
  for (size_t i = 0; i < r.visibility.size(); ++i) {
    shadowed += r.visibility[i] < 0.5f;
    const double x = (double(i % 64) + 0.5) * 4.0 / 64 - 2.0, y = (double(i / 64) + 0.5) * 4.0 / 64 - 2.0;
    expected += std::abs(x) <= 0.6 && std::abs(y) <= 0.6;
  }
  EXPECT_NEAR(shadowed, expected, std::sqrt(double(expected)));
}

TEST_F(RenderGLTest, NoLightsRendersBlackWithAWarning) {
  Scene s;
  s.add_instance({.mesh = s.add_mesh(test::square(2.0f, 0.0f))});
  const auto r = device.render(s, test::top_camera(4.0f, 16), {});
  for (size_t i = 0; i < r.combined.size(); i += 4) EXPECT_EQ(r.combined[i], 0.0f);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("no lights"), std::string::npos);
}

TEST_F(RenderGLTest, AbsurdSizesAreRefusedWithAMessage) {
  Scene s;
  Camera c = test::top_camera(1.0f, 16);
  c.width = 1u << 20;
  EXPECT_THROW(device.render(s, c, {}), std::invalid_argument);
  EXPECT_THROW(device.render(s, test::top_camera(1.0f, 16), {.shadow_map_size = 1 << 20}),
               std::invalid_argument);
}

// The map of `s` (fitted to its bounds) at 64^2 under `light`.
std::vector<float> shadow_map_of(gl::RenderThread& thread, const Scene& s, const Light& light) {
  return thread.run([&] {
    render::GpuScene gpu;
    gpu.sync(s);
    const ShadowFrustum f = fit_shadow_frustum(light, s.bounds());
    const auto lp = render::make_light_params(light, f, true, 64, 1.0f);
    gl::Buffer ubo = gl::Buffer::create();
    glNamedBufferStorage(ubo.id(), sizeof(lp), &lp, 0);
    glBindBufferBase(GL_UNIFORM_BUFFER, ASSM_UBO_LIGHT, ubo.id());
    render::ShadowMapPass pass;
    pass.execute(s, gpu, 64);
    std::vector<float> out(64 * 64);
    glGetTextureImage(pass.shadow_map().id(), 0, GL_RED, GL_FLOAT, GLsizei(out.size() * 4), out.data());
    return out;
  });
}

// The pass keeps the nearest caster without a depth buffer (GL_MIN on
// z_s): whichever is drawn first, the square nearer the light wins where
// both cover a texel, and the farther one shows around it.
TEST(ShadowMapGLTest, KeepsTheCasterNearestTheLightInEitherDrawOrder) {
  gl::RenderThread thread({.debug = true});
  const Light light = test::area_light(0.5f, 3.0f, 10.0f);
  for (const bool near_first : {true, false}) {
    Scene s;
    const uint32_t far_mesh = s.add_mesh(test::square(2.0f, 0.75f)), near_mesh = s.add_mesh(test::square(0.5f, 2.0f));
    for (const uint32_t m : near_first ? std::array{near_mesh, far_mesh} : std::array{far_mesh, near_mesh})
      s.add_instance({.mesh = m});
    const std::vector<float> depth = shadow_map_of(thread, s, light);
    // From the centre of row 32 outwards: the near square (z_s = 3 - 2),
    // then the far one around it (3 - 0.75), then nothing (+inf).
    int stage = 0, seen[3] = {0, 0, 0};
    for (int i = 32; i < 64; ++i) {
      const float z = depth[32 * 64 + size_t(i)];
      const int now = std::abs(z - 1.0f) < 1e-4f ? 0 : std::abs(z - 2.25f) < 1e-4f ? 1 : std::isinf(z) ? 2 : -1;
      ASSERT_GE(now, stage) << "texel " << i << " holds " << z << ", near first: " << near_first;
      stage = now;
      ++seen[now];
    }
    EXPECT_GT(seen[0], 0) << "near first: " << near_first;
    EXPECT_GT(seen[1], 0) << "near first: " << near_first;
  }
  EXPECT_TRUE(thread.debug_log().take().empty());
}

TEST(ShadowMapGLTest, StoresTheDistanceToTheLightPlane) {
  gl::RenderThread thread({.debug = true});
  Scene s;
  s.add_instance({.mesh = s.add_mesh(test::square(2.0f, 0.75f))});
  const Light light = test::area_light(0.5f, 3.0f, 10.0f);
  const std::vector<float> depth = shadow_map_of(thread, s, light);
  // The frustum is fitted to the square, so it fills the whole map.
  EXPECT_NEAR(depth[32 * 64 + 32], 2.25f, 1e-4f);
  EXPECT_NEAR(depth[1 * 64 + 1], 2.25f, 1e-4f);
  EXPECT_TRUE(thread.debug_log().take().empty());
}

}  // namespace
