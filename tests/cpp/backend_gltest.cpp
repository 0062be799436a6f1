// The two backends of the per-pixel stages (needs EGL): the GL compute
// passes and the CPU backend (native/cpu) render the same images, AUTO picks
// the CPU on a software rasteriser, the CPU's image does not depend on its
// thread count, and a cancelled CPU frame stops at once.
#include "gl_test_scene.h"
#include "render/device.h"
#include "render/driver_workarounds.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <future>
#include <string>
#include <thread>

namespace {

using namespace assm;

// A sphere, a raised square and a floor under one light of each type.
Scene test_scene(LightType type) {
  Scene s;
  s.add_instance({.mesh = s.add_mesh(test::square(8.0f, 0.0f))});
  s.add_instance({.mesh = s.add_mesh(uv_sphere_mesh({0.3f, -0.2f, 0.9f}, 0.45f))});
  s.add_instance({.mesh = s.add_mesh(test::square(0.6f, 1.4f, -0.6f, 0.4f))});
  Light l = test::area_light(1.5f, 2.613f, 200.0f);
  l.type = type;
  if (type == LightType::Point || type == LightType::Spot) {
    l.radius = 0.3f;
    l.spot_size = 2.2f;
    l.power = 500.0f;
  } else if (type == LightType::Sun) {
    l.angle = 0.2f;
    l.power = 3.0f;
    l.world = glm::rotate(l.world, 0.3f, glm::vec3(1, 0, 0));
  }
  s.add_light(l);
  return s;
}

// A perspective view from the side, so that section 5.2 sees a sloped floor.
Camera side_camera(uint32_t pixels) {
  Camera c;
  c.view = glm::lookAt(glm::vec3(0, -3.5f, 3.0f), glm::vec3(0, 0, 0.3f), glm::vec3(0, 0, 1));
  c.projection = glm::perspective(0.9f, 1.0f, 0.05f, 50.0f);
  c.width = c.height = pixels;
  return c;
}

class BackendGLTest : public test::DeviceTest {};

// Needs no GL: the workarounds and the AUTO choice from renderer strings.
TEST(DriverWorkaroundsTest, ChosenFromTheRendererString) {
  const auto llvmpipe = render::driver_workarounds("llvmpipe (LLVM 15.0.6, 256 bits)");
  EXPECT_TRUE(llvmpipe.constant_level_fetch && llvmpipe.loop_budget);
  EXPECT_EQ(llvmpipe.defines().size(), 1u);
  const auto nvidia = render::driver_workarounds("NVIDIA H100 PCIe/PCIe/SSE2");
  EXPECT_FALSE(nvidia.constant_level_fetch || nvidia.loop_budget);
  EXPECT_TRUE(nvidia.names().empty());
  EXPECT_TRUE(render::is_software_rasteriser("llvmpipe (LLVM 15.0.6, 256 bits)"));
  EXPECT_TRUE(render::is_software_rasteriser("softpipe"));
  EXPECT_FALSE(render::is_software_rasteriser("NVIDIA H100 PCIe/PCIe/SSE2"));
  EXPECT_FALSE(render::is_software_rasteriser(nullptr));
}

TEST_F(BackendGLTest, AutoPicksTheCpuOnASoftwareRasteriser) {
  const std::string gl = device.info().renderer;
  const bool software = gl.find("llvmpipe") != std::string::npos || gl.find("softpipe") != std::string::npos;
  EXPECT_EQ(device.software_gl(), software) << gl;
  EXPECT_EQ(device.info().workarounds.size(), gl.find("llvmpipe") != std::string::npos ? 3u : 0u);
  const Scene s = test_scene(LightType::Area);
  const auto r = device.render(s, side_camera(24), {.method = render::Method::Hard});
  EXPECT_EQ(r.backend, software ? render::Backend::Cpu : render::Backend::Gpu);
  // GPU still runs where AUTO would not pick it: the GL path keeps working.
  const auto g = device.render(s, side_camera(24), {.method = render::Method::Hard, .device = render::Backend::Gpu});
  EXPECT_EQ(g.backend, render::Backend::Gpu);
  const auto c = device.render(s, side_camera(24), {.method = render::Method::Hard, .device = render::Backend::Cpu});
  EXPECT_EQ(c.backend, render::Backend::Cpu);
}

struct BackendCase {
  render::Method method;
  LightType type;
  int light_split = 0;  // RenderSettings::light_split
};

class BackendMatchGLTest : public ::testing::TestWithParam<BackendCase> {};

std::string match_name(const ::testing::TestParamInfo<BackendCase>& info) {
  const char* types[] = {"Point", "Spot", "Sun", "Area"};
  const int split = info.param.light_split;
  return render::to_string(info.param.method) + "_" + types[int(info.param.type)] +
         (split ? "_Split" + std::to_string(split) : "");
}

void PrintTo(const BackendCase& c, std::ostream* os) { *os << match_name({c, 0}); }

// Default settings (ADAPTIVE with both of section 5's strategies and its
// pull-push, fitted maps, the automatic split): the same image pixel for
// pixel, up to float rounding. Stated bound: 1e-4 in visibility on all but
// 0.5% of the pixels (a receiver on a kernel or pattern threshold can fall
// the other way in the GPU's float than in the CPU's double), and 1e-3 in
// the mean.
TEST_P(BackendMatchGLTest, CpuMatchesGpu) {
  render::Device device({.debug = true});
  const BackendCase c = GetParam();
  const Scene s = test_scene(c.type);
  render::RenderSettings rs{.method = c.method, .light_samples = 64, .shadow_map_size = 512};
  rs.light_split = c.light_split;
  rs.device = render::Backend::Gpu;
  const auto g = device.render(s, side_camera(64), rs);
  rs.device = render::Backend::Cpu;
  const auto k = device.render(s, side_camera(64), rs);
  ASSERT_EQ(g.visibility.size(), k.visibility.size());
  if (c.light_split) {
    EXPECT_EQ(k.counters.at("light_parts"), double(c.light_split * c.light_split));
  }
  int off = 0;
  double worst = 0.0, mean = 0.0, shadowed = 0.0;
  for (size_t i = 0; i < g.visibility.size(); ++i) {
    const double d = std::abs(double(g.visibility[i]) - k.visibility[i]);
    worst = std::max(worst, d);
    off += d > 1e-4;
    mean += double(g.visibility[i]) - k.visibility[i];
    shadowed += g.visibility[i] < 0.99f;
  }
  const double n = double(g.visibility.size());
  if (c.method != render::Method::None) {
    EXPECT_GT(shadowed, n / 50) << "the scene must have shadows";
  }
  EXPECT_LE(off, int(n / 200)) << "worst " << worst;
  EXPECT_LT(std::abs(mean / n), 1e-3);
  // The shading (lighting.glsl against core/lighting.cpp) where the
  // visibility agrees: within 1e-3 of the image's brightest value.
  double radiance = 0.0, brightest = 0.0;
  for (size_t i = 0; i < g.combined.size(); ++i) {
    brightest = std::max(brightest, std::abs(double(g.combined[i])));
    if (std::abs(g.visibility[i / 4] - k.visibility[i / 4]) <= 1e-4f)
      radiance = std::max(radiance, std::abs(double(g.combined[i]) - k.combined[i]));
  }
  EXPECT_LT(radiance, 1e-3 * brightest);
  std::printf("%s: %d of %d pixels over 1e-4, worst %.2e\n", match_name({GetParam(), 0}).c_str(), off, int(n), worst);
  const auto messages = device.take_debug_messages();
  EXPECT_TRUE(messages.empty()) << messages.front();
}

INSTANTIATE_TEST_SUITE_P(
    Methods, BackendMatchGLTest,
    ::testing::Values(BackendCase{render::Method::None, LightType::Area}, BackendCase{render::Method::Hard, LightType::Area},
                      BackendCase{render::Method::Hard, LightType::Point}, BackendCase{render::Method::Ssm, LightType::Area},
                      BackendCase{render::Method::Gbp06, LightType::Area}, BackendCase{render::Method::Pcss, LightType::Area},
                      BackendCase{render::Method::Adaptive, LightType::Area},
                      // The CPU shades a split light as the whole light less
                      // each part's occlusion; the GPU adds up the parts.
                      BackendCase{render::Method::Adaptive, LightType::Area, 3},
                      BackendCase{render::Method::Adaptive, LightType::Point},
                      BackendCase{render::Method::Adaptive, LightType::Spot},
                      BackendCase{render::Method::Adaptive, LightType::Sun},
                      BackendCase{render::Method::Reference, LightType::Area}),
    match_name);

// A coarse sphere with smooth normals under a light above it: in the band
// where the light grazes it, each receiver sees only the light above its
// facet's plane (Receiver::facet). Both backends render the same band, and
// it matches REFERENCE, which tests each light sample against the facet.
TEST_F(BackendGLTest, ASmoothLowPolySphereIsShadedByItsFacetsOnBothBackends) {
  const glm::vec3 c(0.0f, 0.0f, 0.8f);
  const float tilt = glm::radians(70.0f);
  const auto scene = [&](bool sphere_casts_shadow) {
    Scene s;
    s.add_instance({.mesh = s.add_mesh(test::square(8.0f, 0.0f))});
    Mesh sphere = uv_sphere_mesh(c, 0.6f, 8, 4);
    for (const glm::uvec3& t : sphere.triangles)
      for (int k = 0; k < 3; ++k) sphere.corner_normals.push_back(glm::normalize(sphere.positions[t[k]] - c));
    s.add_instance({.mesh = s.add_mesh(std::move(sphere)), .cast_shadow = sphere_casts_shadow});
    // A light low in the sky (20 degrees above the horizon) facing the sphere.
    Light l = test::area_light(1.5f, 0.0f, 300.0f);
    l.world = glm::rotate(glm::translate(glm::mat4(1.0f), c + 2.5f * glm::vec3(std::sin(tilt), 0.0f, std::cos(tilt))),
                          tilt, glm::vec3(0, 1, 0));
    s.add_light(l);
    return s;
  };
  const Scene s = scene(true);
  render::RenderSettings rs{.method = render::Method::Adaptive, .light_samples = 256, .shadow_map_size = 512};
  rs.want_normal = true;
  rs.device = render::Backend::Gpu;
  const auto g = device.render(s, side_camera(96), rs);
  rs.device = render::Backend::Cpu;
  const auto k = device.render(s, side_camera(96), rs);
  rs.method = render::Method::Reference;
  const auto ref = device.render(s, side_camera(96), rs);
  int off = 0, band = 0, facing = 0;
  double band_error = 0.0;
  for (size_t i = 0; i < k.visibility.size(); ++i) {
    off += std::abs(g.visibility[i] - k.visibility[i]) > 1e-4f;
    const glm::vec3 n(k.normal[3 * i], k.normal[3 * i + 1], k.normal[3 * i + 2]);
    if (!(n.z < 0.99f) || !(std::abs(n.x) + std::abs(n.y) > 0.0f)) continue;  // the floor
    if (glm::dot(n, glm::vec3(std::sin(tilt), 0.0f, std::cos(tilt))) > 0.95f) {  // facing the light: nothing clips it
      ++facing;
      EXPECT_GT(k.visibility[i], 0.999f) << "pixel " << i;
    }
    if (ref.visibility[i] > 0.05f && ref.visibility[i] < 0.95f) {
      ++band;
      band_error += std::abs(double(k.visibility[i]) - ref.visibility[i]);
    }
  }
  EXPECT_LE(off, int(k.visibility.size() / 200));
  EXPECT_GT(facing, 10);
  // HARD's test of the light centre against the facet, on both backends.
  rs.method = render::Method::Hard;
  rs.device = render::Backend::Gpu;
  const auto hard_gpu = device.render(s, side_camera(96), rs);
  rs.device = render::Backend::Cpu;
  const auto hard_cpu = device.render(s, side_camera(96), rs);
  int hard_off = 0;
  for (size_t i = 0; i < hard_cpu.visibility.size(); ++i) hard_off += hard_gpu.visibility[i] != hard_cpu.visibility[i];
  EXPECT_LE(hard_off, int(k.visibility.size() / 200));
  // A sphere that casts no shadow does not shadow itself, facets included.
  const Scene unshadowing = scene(false);
  for (const render::Backend b : {render::Backend::Gpu, render::Backend::Cpu}) {
    rs.method = render::Method::Adaptive;
    rs.device = b;
    const auto u = device.render(unshadowing, side_camera(96), rs);
    float darkest = 1.0f;
    for (size_t i = 0; i < u.visibility.size(); ++i) {
      const bool sphere = k.normal[3 * i + 2] < 0.99f && std::abs(k.normal[3 * i]) + std::abs(k.normal[3 * i + 1]) > 0.0f;
      if (sphere && ref.visibility[i] > 0.05f && ref.visibility[i] < 0.95f) darkest = std::min(darkest, u.visibility[i]);
    }
    EXPECT_GT(darkest, 0.999f) << render::to_string(b);
  }
  ASSERT_GT(band, 20);
  // REFERENCE's 256 samples and its own map-sampled self-shadowing.
  EXPECT_LT(band_error / band, 0.05) << band << " band pixels";
  std::printf("facet band: %d pixels, mean error %.4f\n", band, band_error / band);
}

TEST_F(BackendGLTest, TheThreadCountDoesNotChangeTheImage) {
  const Scene s = test_scene(LightType::Area);
  for (const render::Method method : {render::Method::Adaptive, render::Method::Reference}) {
    render::RenderSettings rs{.method = method, .light_samples = 16, .shadow_map_size = 512};
    rs.device = render::Backend::Cpu;
    rs.threads = 1;
    const auto one = device.render(s, side_camera(96), rs);
    EXPECT_EQ(one.counters.at("threads"), 1.0);
    for (int threads : {2, 3, 0}) {
      rs.threads = threads;
      const auto many = device.render(s, side_camera(96), rs);
      const std::string what = render::to_string(method) + ", " + std::to_string(threads) + " threads";
      EXPECT_GT(many.counters.at("threads"), threads == 0 ? 0.0 : double(threads) - 0.5);
      EXPECT_EQ(one.visibility, many.visibility) << what;  // bit-identical
      EXPECT_EQ(one.combined, many.combined) << what;
    }
  }
}

// A bound on the wait after cancel (not a speed test): a frame that takes
// seconds on the CPU backend returns Cancelled within 0.2 s of cancel().
TEST_F(BackendGLTest, ACancelledCpuFrameStopsWithinAFifthOfASecond) {
  Scene s;
  s.add_instance({.mesh = s.add_mesh(test::square(8.0f, 0.0f))});
  s.add_instance({.mesh = s.add_mesh(uv_sphere_mesh({0.3f, -0.2f, 0.9f}, 0.45f))});
  s.add_light(test::area_light(6.0f, 2.613f, 200.0f));
  // Each frame: progress moves during the visibility stage (tiles done, or
  // light samples), then cancel() ends it within 0.2 s.
  const auto cancel_running = [&](const render::RenderSettings& rs) {
    const auto t0 = std::chrono::steady_clock::now();
    auto frame = device.render_async(s, side_camera(256), rs);
    while (device.progress() < 0.02 && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(20))
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    EXPECT_GE(device.progress(), 0.02) << render::to_string(rs.method);
    ASSERT_EQ(frame.wait_for(std::chrono::seconds(0)), std::future_status::timeout) << "the frame must still run";
    const auto cancelled_at = std::chrono::steady_clock::now();
    device.cancel();
    EXPECT_THROW(frame.get(), Cancelled);
    const double wait = std::chrono::duration<double>(std::chrono::steady_clock::now() - cancelled_at).count();
    EXPECT_LT(wait, 0.2) << render::to_string(rs.method) << " after "
                         << std::chrono::duration<double>(cancelled_at - t0).count() << " s";
  };
  render::RenderSettings rs{.method = render::Method::Ssm, .shadow_map_size = 2048, .light_split = 1};
  rs.device = render::Backend::Cpu;
  rs.threads = 1;
  cancel_running(rs);
  // REFERENCE on the CPU backend: one hard map per light sample.
  rs.method = render::Method::Reference;
  rs.light_samples = 1 << 16;
  cancel_running(rs);
  // A frame after the cancel renders.
  const auto after = device.render(test_scene(LightType::Area), side_camera(16), {.method = render::Method::Hard});
  EXPECT_EQ(after.visibility.size(), 256u);
}

}  // namespace
