// GPU v-buffer of the soft methods against the CPU reference of the same
// algorithm, pixel by pixel (needs EGL).
#include "core/soft_visibility.h"
#include "gl_test_scene.h"
#include "render/device.h"
#include "render/hsm_pass.h"
#include "render/light_params.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

namespace {

using namespace assm;

struct Case {
  render::Method method;
  Integral integral;
  float light_size;  // area side, spot radius, sun angular diameter (radians)
  int shadow_map_size = 256;
  LightType type = LightType::Area;
  AreaShape shape = AreaShape::Square;
};

Light test_light(const Case& c) {
  Light l = test::area_light(c.light_size, 2.613f, 200.0f);
  l.type = c.type;
  l.shape = c.shape;
  l.size_y = 0.6f * c.light_size;  // ellipses
  if (c.type == LightType::Spot) {
    l.radius = c.light_size;
    l.spot_size = 2.2f;
  } else if (c.type == LightType::Sun) {
    l.angle = c.light_size;
    l.power = 3.0f;
  }
  return l;
}

// Each case on both backends: the GL compute passes and the CPU backend
// against the CPU reference of the same algorithm.
class SoftVisibilityGLTest : public ::testing::TestWithParam<std::tuple<Case, render::Backend>> {};

std::string case_name(const ::testing::TestParamInfo<std::tuple<Case, render::Backend>>& info) {
  const auto& [c, backend] = info.param;
  const char* types[] = {"Point", "Spot", "Sun", "Area"};
  const char* shapes[] = {"Square", "Rectangle", "Disk", "Ellipse"};
  std::string name = render::to_string(c.method) + "_" + (c.integral == Integral::Area ? "Area" : "Weighted") + "_" +
                     types[int(c.type)] + (c.type == LightType::Area ? shapes[int(c.shape)] : "") + "_" +
                     std::to_string(int(c.light_size * 100)) + "cm_map" + std::to_string(c.shadow_map_size) + "_" +
                     render::to_string(backend);
  return name;
}

void PrintTo(const Case& c, std::ostream* os) {
  *os << case_name({std::tuple(c, render::Backend::Auto), 0}).c_str();
}

TEST_P(SoftVisibilityGLTest, BackendMatchesCpuReference) {
  const Case param = std::get<0>(GetParam());
  render::Device device({.debug = true});
  Scene s;
  s.add_instance({.mesh = s.add_mesh(test::square(8.0f, 0.0f))});
  s.add_instance({.mesh = s.add_mesh(uv_sphere_mesh({0.3f, -0.2f, 0.9f}, 0.45f))});
  s.add_instance({.mesh = s.add_mesh(test::square(0.6f, 1.4f, -0.6f, 0.4f))});
  // Heights chosen off round numbers: kernel borders that fall exactly on an
  // HSM texel border round differently in float (GPU) and double (CPU).
  s.add_light(test_light(param));
  render::RenderSettings settings;
  settings.method = param.method;
  settings.integral = param.integral;
  settings.shadow_map_size = param.shadow_map_size;
  settings.want_position = settings.want_normal = true;
  settings.capture_light = 0;
  settings.light_split = 1;  // the CPU reference computes the light whole
  settings.want_debug = true;
  settings.kernel_threshold = 16.0f;  // small, so that coarse HSM levels are exercised
  settings.screen_adaptive = false;   // every penumbra pixel computed (section 5.2 has its own tests)
  settings.device = std::get<1>(GetParam());
  const Camera cam = test::top_camera(4.0f, 48);
  const render::RenderResult r = device.render(s, cam, settings);
  ASSERT_EQ(r.captured.resolution, param.shadow_map_size);

  const ShadowMapData sm = r.captured.shadow_map_data();
  const Hsm hsm = build_hsm(sm);
  const LightShape light = render::light_shape(r.captured.params);
  const std::vector<ShadowMapData> levels = hsm_level_maps(sm, hsm);
  int compared = 0, off = 0, penumbra = 0, kernel_off = 0;
  double worst = 0.0;
  for (size_t i = 0; i < size_t(48 * 48); ++i) {
    const glm::vec3 pw(r.position[3 * i], r.position[3 * i + 1], r.position[3 * i + 2]);
    const glm::vec3 nw(r.normal[3 * i], r.normal[3 * i + 1], r.normal[3 * i + 2]);
    const Receiver rc = r.captured.receiver(pw, nw);
    double cpu = 1.0;
    if (param.method == render::Method::Ssm) {
      const SsmResult res = ssm_visibility(sm, hsm, light, rc, 0.0f, param.integral);
      cpu = res.visibility;
      penumbra += res.cls == PixelClass::Penumbra;
      // The debug pass shows the same classification and kernel of eq. (1).
      const double k = 2.0 * std::max(res.kernel_half.x, res.kernel_half.y);
      kernel_off += int(res.cls) != int(r.debug[4 * i]) ||
                    (res.cls == PixelClass::Penumbra && std::abs(k - r.debug[4 * i + 2]) > 1e-3 * k + 1e-3);
    } else if (param.method == render::Method::Adaptive) {
      const AdaptiveResult res = adaptive_visibility(levels, hsm, light, rc, {16.0, 0.05, 0.0f, param.integral});
      cpu = res.visibility;
      penumbra += res.cls == PixelClass::Penumbra;
      // The debug pass shows the same continuous level lambda (eq. 3).
      if (res.cls == PixelClass::Penumbra) kernel_off += std::abs(res.lambda - r.debug[4 * i + 1]) > 0.01;
    } else if (param.method == render::Method::Gbp06) {
      cpu = gbp06_visibility(sm, hsm, light, rc, param.integral);
    } else {
      cpu = pcss_visibility(sm, hsm, light, rc);
    }
    const double d = std::abs(cpu - r.visibility[i]);
    worst = std::max(worst, d);
    off += d > 0.02;  // float on the GPU, double on the CPU
    ++compared;
  }
  EXPECT_EQ(compared, 48 * 48);
  if (param.method == render::Method::Ssm || param.method == render::Method::Adaptive) {
    EXPECT_GT(penumbra, 100);
    // Kernel borders that fall on an HSM texel border can round the other
    // way in float (GPU) than in double (CPU): a few percent of the pixels.
    EXPECT_LE(kernel_off, compared / 40);
  }
  // Stated tolerance: 0.02 per pixel on all but 1% of the pixels (receivers
  // exactly on a contour can flip the light centre's inside/outside test).
  EXPECT_LE(off, compared / 100) << "worst " << worst;
  const auto messages = device.take_debug_messages();
  EXPECT_TRUE(messages.empty()) << messages.front();
}

INSTANTIATE_TEST_SUITE_P(Methods, SoftVisibilityGLTest,
                         ::testing::Combine(::testing::Values(Case{render::Method::Ssm, Integral::Weighted, 1.0f},
                                           Case{render::Method::Ssm, Integral::Area, 2.5f},
                                           Case{render::Method::Ssm, Integral::Weighted, 2.5f},
                                           Case{render::Method::Ssm, Integral::Weighted, 2.5f, 1024},
                                           Case{render::Method::Adaptive, Integral::Weighted, 2.5f, 1024},
                                           Case{render::Method::Adaptive, Integral::Area, 1.0f, 512},
                                           Case{render::Method::Ssm, Integral::Weighted, 0.5f, 512, LightType::Spot},
                                           Case{render::Method::Ssm, Integral::Area, 0.35f, 512, LightType::Sun},
                                           Case{render::Method::Adaptive, Integral::Weighted, 0.35f, 512, LightType::Sun},
                                           Case{render::Method::Gbp06, Integral::Weighted, 0.5f, 256, LightType::Spot},
                                           Case{render::Method::Ssm, Integral::Weighted, 2.0f, 512, LightType::Area, AreaShape::Ellipse},
                                           Case{render::Method::Ssm, Integral::Area, 2.0f, 256, LightType::Area, AreaShape::Disk},
                                           Case{render::Method::Gbp06, Integral::Weighted, 2.0f, 256, LightType::Area, AreaShape::Disk},
                                           Case{render::Method::Gbp06, Integral::Weighted, 2.5f},
                                           Case{render::Method::Pcss, Integral::Weighted, 2.5f}),
                                            ::testing::Values(render::Backend::Gpu, render::Backend::Cpu)),
                         case_name);

}  // namespace

namespace {

// The GPU HSM (hsm.comp) against the CPU's, level by level.
TEST(HsmGLTest, MatchesTheCpuHsm) {
  gl::RenderThread thread({.debug = true});
  ShadowMapData sm;
  sm.resolution = 64;
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> U(0.5f, 9.0f);
  for (int k = 0; k < 64 * 64; ++k) sm.depth.push_back(k % 13 == 0 ? std::numeric_limits<float>::infinity() : U(rng));
  const Hsm cpu = build_hsm(sm);
  const std::vector<std::vector<float>> gpu = thread.run([&] {
    gl::Texture2D map(GL_R32F, 64, 64);
    glTextureSubImage2D(map.id(), 0, 0, 0, 64, 64, GL_RED, GL_FLOAT, sm.depth.data());
    render::HsmPass pass;
    pass.execute(map);
    std::vector<std::vector<float>> levels;
    for (int l = 0; l <= cpu.top(); ++l) {
      const int n = 64 >> l;
      std::vector<float> v(size_t(n) * size_t(n) * 2);
      glGetTextureImage(pass.hsm().id(), l, GL_RG, GL_FLOAT, GLsizei(v.size() * 4), v.data());
      levels.push_back(std::move(v));
    }
    return levels;
  });
  for (int l = 0; l <= cpu.top(); ++l)
    for (int j = 0; j < cpu.size[size_t(l)]; ++j)
      for (int i = 0; i < cpu.size[size_t(l)]; ++i) {
        const size_t k = 2 * (size_t(j) * size_t(cpu.size[size_t(l)]) + size_t(i));
        ASSERT_EQ(gpu[size_t(l)][k], cpu.at(l, i, j).x) << "level " << l << " texel " << i << "," << j;
        ASSERT_EQ(gpu[size_t(l)][k + 1], cpu.at(l, i, j).y) << "level " << l;
      }
  EXPECT_TRUE(thread.debug_log().take().empty());
}

}  // namespace
