// Shadow maps fitted to the camera's receivers on the GPU (needs EGL): the
// receivers' window against a CPU reduction of the same positions, and a
// render whose fitted map keeps an occluder outside the receivers' window.
#include "core/polygon_irradiance.h"
#include "core/primitives.h"
#include "gl/render_thread.h"
#include "gl_test_scene.h"
#include "render/device.h"
#include "render/receiver_window_pass.h"
#include "shaders/gpu_types.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

using namespace assm;

TEST(ReceiverWindowGLTest, MatchesACpuReduction) {
  gl::RenderThread thread({.debug = true});
  const int w = 45, h = 29;
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> U(-3.0f, 3.0f);
  std::vector<float> pos(size_t(w * h) * 4);
  for (size_t i = 0; i < size_t(w * h); ++i) {
    pos[4 * i] = U(rng);
    pos[4 * i + 1] = U(rng);
    pos[4 * i + 2] = U(rng);          // some behind the light at z = 2
    pos[4 * i + 3] = U(rng) > -2.0f;  // coverage
  }
  for (const bool ortho : {false, true}) {
    ShadowFrustum f;
    f.valid = true;
    f.orthographic = ortho;
    f.view = glm::lookAt(glm::vec3(0.5f, 0, 2), glm::vec3(0.3f, 0.2f, 0), glm::vec3(0, 1, 0));
    f.z_near = 0.05f;
    ReceiverWindow cpu;
    for (size_t i = 0; i < size_t(w * h); ++i) {
      const glm::vec3 q(f.view * glm::vec4(pos[4 * i], pos[4 * i + 1], pos[4 * i + 2], 1.0f));
      const float d = -q.z;
      if (pos[4 * i + 3] <= 0.0f || (!ortho && d <= f.z_near)) continue;
      const glm::vec2 c = ortho ? glm::vec2(q) : glm::vec2(q) / d;
      cpu.lo = glm::min(cpu.lo, c);
      cpu.hi = glm::max(cpu.hi, c);
      cpu.depth_max = std::max(cpu.depth_max, d);
    }
    const ReceiverWindow gpu = thread.run([&] {
      gl::Texture2D tex(GL_RGBA32F, w, h);
      glTextureSubImage2D(tex.id(), 0, 0, 0, w, h, GL_RGBA, GL_FLOAT, pos.data());
      gpu::FrameParams frame{};
      frame.size = glm::uvec4(w, h, 1, 0);
      gl::Buffer ubo = gl::Buffer::create();
      glNamedBufferStorage(ubo.id(), sizeof(frame), &frame, 0);
      glBindBufferBase(GL_UNIFORM_BUFFER, ASSM_UBO_FRAME, ubo.id());
      render::ReceiverWindowPass pass;
      return pass.execute(tex, f);
    });
    ASSERT_FALSE(gpu.empty());
    const float tol = 1e-5f * (1.0f + std::abs(cpu.hi.x) + std::abs(cpu.lo.x));
    EXPECT_NEAR(gpu.lo.x, cpu.lo.x, tol * 40);  // a perspective divide may round differently
    EXPECT_NEAR(gpu.lo.y, cpu.lo.y, tol * 40);
    EXPECT_NEAR(gpu.hi.x, cpu.hi.x, tol * 40);
    EXPECT_NEAR(gpu.hi.y, cpu.hi.y, tol * 40);
    EXPECT_NEAR(gpu.depth_max, cpu.depth_max, 1e-5f);
    EXPECT_TRUE(thread.debug_log().take().empty());
  }
}

class FitRenderGLTest : public test::DeviceTest {};

TEST_F(FitRenderGLTest, KeepsOccludersOutsideTheReceiversWindow) {
  // A 2 m light at 4 m over a 20 m floor; the camera sees 2 m of it (image
  // coordinates within 0.25 of the axis). An occluder 1 m under the light
  // at x 0.55..0.8 (image 0.55..0.8) shadows the seen floor only from the
  // light's border: its penumbra must survive the fit.
  Scene s;
  s.add_instance({.mesh = s.add_mesh(test::square(20.0f, 0.0f))});
  // (1.5 m long along y, so that it hides a sixth of the light.)
  s.add_instance({.mesh = s.add_mesh(square_mesh(0.25f, 3.0f, 0.675f, 0.0f)),
                  .world = glm::scale(glm::mat4(1.0f), {1.0f, 6.0f, 1.0f}),
                  .camera_visible = false});
  s.add_light(test::area_light(2.0f, 4.0f, 100.0f));
  const Camera cam = test::top_camera(2.0f, 48);
  for (const auto method : {render::Method::Ssm, render::Method::Adaptive}) {
    render::RenderSettings fit{.method = method, .shadow_map_size = 256};
    fit.light_split = 1;  // one map, the one being fitted
    render::RenderSettings whole = fit;
    whole.fit_to_view = false;
    const auto a = device.render(s, cam, fit), b = device.render(s, cam, whole);
    EXPECT_EQ(a.counters.at("fitted_maps"), 1.0);
    EXPECT_LT(a.counters.at("fit_ratio"), 0.5);  // 2.5 (the floor) down to about 1
    EXPECT_EQ(b.counters.count("fitted_maps") ? b.counters.at("fitted_maps") : 0.0, 0.0);
    // Against the exact visibility: the occluder back-projected from p onto
    // the light plane is the rectangle 4/3 o - p/3, cut by the light.
    double darkest = 1.0, err_fit = 0.0, err_whole = 0.0;
    const int n = int(cam.width);
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double px = (i + 0.5) * 2.0 / n - 1.0, py = 1.0 - (j + 0.5) * 2.0 / n;
        const auto rect = [](double x0, double x1, double y0, double y1) {
          return std::vector<glm::dvec3>{{x0, y0, 4}, {x1, y0, 4}, {x1, y1, 4}, {x0, y1, 4}};
        };
        const glm::dvec3 p(px, py, 0), up(0, 0, 1);
        const double x0 = std::max(-1.0, 4.0 / 3 * 0.55 - px / 3), x1 = std::min(1.0, 4.0 / 3 * 0.8 - px / 3);
        const double y0 = std::max(-1.0, -1.0 - py / 3), y1 = std::min(1.0, 1.0 - py / 3);
        const double occluded = x1 > x0 ? polygon_projected_solid_angle(rect(x0, x1, y0, y1), p, up) : 0.0;
        const double exact = 1.0 - occluded / polygon_projected_solid_angle(rect(-1, 1, -1, 1), p, up);
        const size_t k = size_t(j * n + i);
        darkest = std::min(darkest, double(a.visibility[k]));
        err_fit += std::abs(double(a.visibility[k]) - exact);
        err_whole += std::abs(double(b.visibility[k]) - exact);
      }
    err_fit /= double(n * n);
    err_whole /= double(n * n);
    // The penumbra is there, and at least as right as with the whole
    // scene's map (whose texels are 2.5 times as wide; the fitted window is
    // rounded up to its ladder step, up to 19% wider than the receivers'
    // need).
    EXPECT_LT(darkest, 0.9);
    EXPECT_LT(err_fit, 0.0075) << render::to_string(method);
    EXPECT_LT(err_fit, err_whole + 0.001) << render::to_string(method);
  }
}

// Texel snapping (core/shadow_fit.h stabilise): a camera move of 1 mm, far
// less than a texel, leaves the fitted map bit for bit as it was; a pan of
// 0.3 m moves a sun's map by whole texels, which sample the same points.
TEST_F(FitRenderGLTest, ACameraMoveLeavesTheMapsTexelsWhereTheyWere) {
  Scene s;
  s.add_instance({.mesh = s.add_mesh(test::square(20.0f, 0.0f))});
  s.add_instance({.mesh = s.add_mesh(test::square(0.5f, 0.6f, 0.3f, -0.2f))});
  Light sun;
  sun.type = LightType::Sun;
  sun.power = 3.0f;
  sun.angle = 0.05f;
  sun.world = glm::rotate(glm::mat4(1.0f), 0.4f, glm::vec3(1, 0.3f, 0));
  for (const Light& light : {test::area_light(2.0f, 4.0f, 100.0f), sun}) {
    Scene scene = s;
    scene.add_light(light);
    const auto render = [&](glm::vec3 move) {
      Camera cam = test::top_camera(3.0f, 48);
      cam.view = glm::translate(cam.view, -move);
      render::RenderSettings rs{.method = render::Method::Adaptive, .shadow_map_size = 256};
      rs.light_split = 1;
      rs.capture_light = 0;
      return device.render(scene, cam, rs);
    };
    const auto a = render({0, 0, 0}), b = render({1e-3f, 0, 0});
    ASSERT_EQ(a.captured.resolution, 256);
    EXPECT_EQ(a.counters.at("fitted_maps"), 1.0);
    EXPECT_EQ(a.captured.params.shadow_view_proj, b.captured.params.shadow_view_proj) << light.name;
    EXPECT_EQ(a.captured.shadow_map, b.captured.shadow_map) << light.name;
    if (light.type != LightType::Sun) continue;
    // A pan of 0.3 m: the window's centre moves by a whole number of texels.
    const auto c = render({0.3f, 0, 0});
    ASSERT_EQ(a.captured.params.texel_scale, c.captured.params.texel_scale) << "the same ladder step";
    const glm::vec2 shift = glm::vec2((c.captured.params.shadow_view * glm::inverse(a.captured.params.shadow_view))[3]);
    const glm::vec2 texels = -shift / a.captured.params.texel_scale;
    EXPECT_NEAR(texels.x, std::round(texels.x), 1e-2f);
    EXPECT_NEAR(texels.y, std::round(texels.y), 1e-2f);
    EXPECT_GT(std::abs(texels.x) + std::abs(texels.y), 0.5f) << "the pan should move the window";
    // The texels both maps hold: the same depths, shifted (up to the
    // rasteriser's rounding of the depth plane at other window coordinates).
    const int n = 256, dx = int(std::round(texels.x)), dy = int(std::round(texels.y));
    int same = 0, compared = 0;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const int ci = i - dx, cj = j - dy;
        if (ci < 0 || cj < 0 || ci >= n || cj >= n) continue;
        ++compared;
        const float za = a.captured.shadow_map[size_t(j * n + i)], zc = c.captured.shadow_map[size_t(cj * n + ci)];
        same += za == zc || std::abs(za - zc) <= 1e-5f * std::abs(za);
      }
    EXPECT_GT(compared, n * n / 2);
    EXPECT_GE(same, compared - compared / 1000) << same << " of " << compared;
  }
}

}  // namespace
