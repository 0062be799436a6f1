// Section 5.2 and 6 on the GPU (needs EGL): pull-push against its CPU
// definition, the view-dependent selection against a CPU evaluation of
// eq. (4)-(6) and the discontinuity buffer, and the packed list against the
// selection.
#include "core/pull_push.h"
#include "core/screen_selection.h"
#include "core/soft_visibility.h"
#include "gl/render_thread.h"
#include "gl_test_scene.h"
#include "render/device.h"
#include "render/light_params.h"
#include "render/pull_push_pass.h"
#include "shaders/gpu_types.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <set>

namespace {

using namespace assm;

TEST(PullPushGLTest, MatchesTheCpuDefinition) {
  gl::RenderThread thread({.debug = true});
  for (const auto& [w, h] : {std::pair{37, 23}, std::pair{64, 64}, std::pair{1, 9}}) {
    std::mt19937 rng(uint32_t(w * h));
    std::uniform_real_distribution<float> U(0.0f, 1.0f);
    std::vector<float> v(size_t(w * h)), wt(v.size());
    for (size_t i = 0; i < v.size(); ++i) {
      wt[i] = U(rng) < 0.15f ? 1.0f : 0.0f;
      v[i] = wt[i] > 0.0f ? U(rng) : 9.0f;
    }
    const std::vector<float> cpu = pull_push(v, wt, w, h);
    const std::vector<float> gpu = thread.run([&] {
      gl::Texture2D vb(GL_R32F, w, h), wb(GL_R32F, w, h);
      glTextureSubImage2D(vb.id(), 0, 0, 0, w, h, GL_RED, GL_FLOAT, v.data());
      glTextureSubImage2D(wb.id(), 0, 0, 0, w, h, GL_RED, GL_FLOAT, wt.data());
      render::PullPushPass pass;
      pass.execute(vb, wb);
      std::vector<float> out(v.size());
      glGetTextureImage(vb.id(), 0, GL_RED, GL_FLOAT, GLsizei(out.size() * 4), out.data());
      return out;
    });
    for (size_t i = 0; i < v.size(); ++i) ASSERT_NEAR(gpu[i], cpu[i], 1e-5f) << w << "x" << h << " at " << i;
    EXPECT_TRUE(thread.debug_log().take().empty());
  }
}

// A large light over a sphere and a raised square, seen from above: wide
// penumbrae (about 100 pixels) that the selection thins out.
struct ScreenAdaptiveScene {
  Scene scene;
  Camera cam = test::top_camera(4.0f, 160);
  ScreenAdaptiveScene() {
    scene.add_instance({.mesh = scene.add_mesh(test::square(8.0f, 0.0f))});
    scene.add_instance({.mesh = scene.add_mesh(uv_sphere_mesh({0.3f, -0.2f, 0.9f}, 0.45f))});
    scene.add_instance({.mesh = scene.add_mesh(test::square(0.6f, 1.4f, -0.6f, 0.4f))});
    scene.add_light(test::area_light(2.5f, 2.613f, 200.0f));
  }
  render::RenderSettings settings() const {
    render::RenderSettings s;
    s.method = render::Method::Adaptive;
    s.shadow_map_size = 512;
    s.want_debug = s.want_depth = s.want_normal = s.want_position = s.want_penumbra_list = true;
    s.capture_light = 0;
    s.light_split = 1;  // the CPU evaluations take the light whole
    return s;
  }
};

// Both backends select by eq. (6); the GPU's packed list (section 6) is
// checked on the GPU backend only (the CPU's tile scheduler needs none).
class ScreenAdaptiveGLTest : public ::testing::TestWithParam<render::Backend> {};

std::string backend_name(const ::testing::TestParamInfo<render::Backend>& info) {
  return render::to_string(info.param);
}

TEST_P(ScreenAdaptiveGLTest, SelectionMatchesEquation6AndThePackedListHoldsExactlyIt) {
  render::Device device({.debug = true});
  const ScreenAdaptiveScene sc;
  render::RenderSettings s = sc.settings();
  s.device = GetParam();
  const render::RenderResult r = device.render(sc.scene, sc.cam, s);
  const int W = 160, H = 160;

  // CPU evaluation of the selection, in GL window coordinates (row 0 at the bottom).
  const auto gl_index = [&](int x, int y) { return size_t(H - 1 - y) * size_t(W) + size_t(x); };
  std::vector<float> depth(size_t(W * H)), normal(size_t(3 * W * H));
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const size_t i = gl_index(x, y), o = size_t(y * W + x);
      depth[o] = r.depth[i] < 1e9f ? r.depth[i] : 0.0f;
      for (int c = 0; c < 3; ++c) normal[3 * o + size_t(c)] = r.normal[3 * i + size_t(c)];
    }
  const std::vector<uint8_t> edges = discontinuity_mask(depth, normal, W, H, discontinuity_radius(s.pattern_size));
  const ShadowMapData sm = r.captured.shadow_map_data();
  const Hsm hsm = build_hsm(sm);
  const LightShape light = render::light_shape(r.captured.params);
  const double eta = 0.5 * H * sc.cam.projection[1][1];
  const gpu::FrameParams frame = render::frame_params(sc.cam);
  const double light_width = 2.0 * std::min(light.half_extent.x, light.half_extent.y);
  int penumbra = 0, selected = 0, mismatched = 0, near_edges = 0, narrower = 0;
  std::vector<uint8_t> gpu_selected(size_t(W * H), 0);
  // Eq. (5) at every penumbra pixel (+inf elsewhere), then eq. (6) with the
  // smallest within the discontinuity radius around each pixel.
  constexpr float inf = std::numeric_limits<float>::infinity();
  std::vector<float> s_scr(size_t(W * H), inf);
  const auto receiver = [&](int x, int y, glm::vec3& pw, glm::vec3& nw) {
    const size_t i = gl_index(x, y);
    pw = {r.position[3 * i], r.position[3 * i + 1], r.position[3 * i + 2]};
    nw = {r.normal[3 * i], r.normal[3 * i + 1], r.normal[3 * i + 2]};
    return r.captured.receiver(pw, nw);
  };
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      glm::vec3 pw, nw;
      const Receiver rc = receiver(x, y, pw, nw);
      const SsmResult k = classify(sm, hsm, light, rc);
      if (k.cls != PixelClass::Penumbra || int(r.debug[4 * gl_index(x, y)]) != 2) continue;
      const double w = 2.0 * std::max(k.kernel_half.x, k.kernel_half.y);
      const double z_occ = occluder_depth(sm, hsm, rc, w, s.kernel_threshold).z;
      const double s_obj = z_occ > 0.0 ? penumbra_object_size(light_width, -rc.p.z, z_occ)
                                       : kernel_penumbra_size(2.0 * std::min(k.kernel_half.x, k.kernel_half.y),
                                                              -rc.p.z, sm.tan_half, sm.resolution);
      const double n_dot_v = std::abs(glm::normalize(nw).z);  // the camera looks down -Z
      s_scr[size_t(y * W + x)] = float(penumbra_screen_size(s_obj, eta, 1.0, n_dot_v));
    }
  const int radius = penumbra_window_radius(s.pattern_size);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const size_t i = gl_index(x, y);
      const bool gpu = r.debug[4 * i + 3] > 0.5f;
      gpu_selected[size_t(y * W + x)] = gpu;
      const float own = s_scr[size_t(y * W + x)];
      if (!(own < inf)) continue;
      ++penumbra;
      selected += gpu;
      float around = own;
      for (int v = std::max(0, y - radius); v <= std::min(H - 1, y + radius); ++v)
        for (int u = std::max(0, x - radius); u <= std::min(W - 1, x + radius); ++u)
          around = std::min(around, s_scr[size_t(v * W + u)]);
      narrower += around < own;
      bool cpu = true;
      if (edges[size_t(y * W + x)]) {
        ++near_edges;
      } else {
        glm::vec3 pw, nw;
        receiver(x, y, pw, nw);
        cpu = selected_on_surface(around, s.s_min, s.pattern_size, pw, glm::normalize(nw), frame, x, y);
      }
      mismatched += cpu != gpu;
    }
  EXPECT_GT(narrower, 0);  // the window lowers s_scr where the penumbra narrows
  EXPECT_GT(penumbra, 3000);
  EXPECT_GT(near_edges, 200);
  // The selection skips most of these wide penumbrae...
  EXPECT_LT(selected, penumbra / 2);
  EXPECT_GT(selected, penumbra / 16);
  // ...exactly where eq. (6) says, but for float rounding at thresholds.
  EXPECT_LE(mismatched, penumbra / 100) << mismatched << " of " << penumbra;
  EXPECT_EQ(r.backend, GetParam());
  if (GetParam() == render::Backend::Cpu) return;

  // The packed list: each selected pixel exactly once, either packed or in a
  // dense block; packed pixels are selected; dense blocks are dense.
  std::set<uint32_t> dense(r.dense_blocks.begin(), r.dense_blocks.end());
  EXPECT_EQ(dense.size(), r.dense_blocks.size());
  std::set<uint32_t> packed;
  for (const uint32_t p : r.packed_pixels) {
    const int x = int(p & 0xFFFF), y = int(p >> 16);
    ASSERT_TRUE(x < W && y < H);
    EXPECT_TRUE(packed.insert(p).second) << "duplicate " << x << "," << y;
    EXPECT_TRUE(gpu_selected[size_t(y * W + x)]) << x << "," << y;
    EXPECT_FALSE(dense.count(uint32_t(x / ASSM_BLOCK) | uint32_t(y / ASSM_BLOCK) << 16));
  }
  for (const uint32_t b : r.dense_blocks) {
    int n = 0;
    for (int k = 0; k < ASSM_BLOCK * ASSM_BLOCK; ++k) {
      const int x = int(b & 0xFFFF) * ASSM_BLOCK + k % ASSM_BLOCK, y = int(b >> 16) * ASSM_BLOCK + k / ASSM_BLOCK;
      n += x < W && y < H && gpu_selected[size_t(y * W + x)];
    }
    EXPECT_GE(n, ASSM_DENSE_BLOCK_PIXELS);
  }
  int listed = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      if (!gpu_selected[size_t(y * W + x)]) continue;
      const bool in_dense = dense.count(uint32_t(x / ASSM_BLOCK) | uint32_t(y / ASSM_BLOCK) << 16) > 0;
      const bool in_packed = packed.count(uint32_t(x) | uint32_t(y) << 16) > 0;
      EXPECT_TRUE(in_dense != in_packed) << x << "," << y;
      ++listed;
    }
  int dense_selected = 0;
  for (const uint32_t b : r.dense_blocks)
    for (int k = 0; k < ASSM_BLOCK * ASSM_BLOCK; ++k) {
      const int x = int(b & 0xFFFF) * ASSM_BLOCK + k % ASSM_BLOCK, y = int(b >> 16) * ASSM_BLOCK + k / ASSM_BLOCK;
      dense_selected += x < W && y < H && gpu_selected[size_t(y * W + x)];
    }
  EXPECT_EQ(size_t(listed), r.packed_pixels.size() + size_t(dense_selected));
  EXPECT_GT(r.dense_blocks.size(), 0u);
  EXPECT_GT(r.packed_pixels.size(), 0u);
  const auto messages = device.take_debug_messages();
  EXPECT_TRUE(messages.empty()) << messages.front();
}

TEST_P(ScreenAdaptiveGLTest, ComputedPixelsAreExactAndTheReconstructionStaysClose) {
  render::Device device({.debug = true});
  const ScreenAdaptiveScene sc;
  render::RenderSettings s = sc.settings();
  s.device = GetParam();
  const render::RenderResult sparse = device.render(sc.scene, sc.cam, s);
  // The reference, every penumbra pixel computed, from the CPU backend for
  // both (BackendMatchGLTest holds the backends to each other): on
  // llvmpipe the GPU backend takes 40 s for it.
  s.screen_adaptive = false;
  s.device = render::Backend::Cpu;
  const render::RenderResult full = device.render(sc.scene, sc.cam, s);
  // Computed pixels hold the visibility computed at them: the lattice's
  // cells here (1/8 m, 5 pixels) have their centres on pixel centres, so a
  // sample's cell centre is its pixel's receiver, and the reconstruction
  // on the surface (core/surface_lattice.h) gives its value back. Where the
  // penumbra narrows within the discontinuity radius (window_minimum), a
  // finer lattice is used, whose centres lie within a pixel of their pixels'
  // receivers: those few hold the visibility a fraction of a pixel away.
  // The others are reconstructed and stay close to it.
  int computed = 0, off = 0;
  double worst = 0.0;
  double sq = 0.0;
  int n = 0;
  for (size_t i = 0; i < full.visibility.size(); ++i) {
    if (full.position.empty() || sparse.debug[4 * i] != 2.0f) continue;
    const double d = double(sparse.visibility[i]) - full.visibility[i];
    if (sparse.debug[4 * i + 3] > 0.5f) {
      ++computed;
      off += std::abs(d) > 1e-4;
      worst = std::max(worst, std::abs(d));
    }
    sq += d * d;
    ++n;
  }
  EXPECT_GT(computed, 200);
  EXPECT_LE(off, computed / 500) << "computed pixels off by over 1e-4";
  EXPECT_LT(worst, 0.01);
  const double rmse = std::sqrt(sq / n);
  EXPECT_LT(rmse, 0.02) << "over " << n << " penumbra pixels";
  std::printf("reconstruction RMSE over %d penumbra pixels: %.4f (%d computed)\n", n, rmse, computed);
  EXPECT_TRUE(device.take_debug_messages().empty());
}

TEST_P(ScreenAdaptiveGLTest, ACameraPanByWholePixelsMovesTheShadowWithTheImage) {
  // The camera moved right by one pixel: each pixel shows what its right
  // neighbour showed, and with the lattice, the samples, the reconstruction
  // and the pull-push's grid all on the surface its visibility is what the
  // neighbour's was. The first camera sits a third of a pixel off the
  // cells' grid, so samples lie off the pixels' centres. With only the
  // pull-push on a grid fixed to the screen, 70% of them change by more
  // than 1e-4.
  render::Device device({.debug = true});
  const ScreenAdaptiveScene sc;
  render::RenderSettings s = sc.settings();
  s.device = GetParam();
  s.want_penumbra_list = false;
  const float pixel = 4.0f / 160.0f;
  const auto camera = [&](float dx) {
    Camera c = sc.cam;
    const glm::vec3 eye(0.33f * pixel + dx, 0.21f * pixel, 1.0f);
    c.view = glm::lookAt(eye, eye - glm::vec3(0, 0, 1), glm::vec3(0, 1, 0));
    return c;
  };
  const render::RenderResult a = device.render(sc.scene, camera(0.0f), s);
  const render::RenderResult b = device.render(sc.scene, camera(pixel), s);
  const int W = 160, H = 160, margin = 3 * s.pattern_size;
  int compared = 0, changed = 0;
  float worst = 0.0f;
  for (int y = margin; y < H - margin; ++y)
    for (int x = margin; x + 1 < W - margin; ++x) {
      const size_t i = size_t(y * W + x);
      if (int(b.debug[4 * i]) != 2) continue;  // penumbra receivers
      const float d = std::abs(b.visibility[i] - a.visibility[i + 1]);
      ++compared;
      changed += d > 1e-4f;
      worst = std::max(worst, d);
    }
  EXPECT_GT(compared, 3000);
  EXPECT_LE(changed, compared / 1000) << changed << " of " << compared << ", worst " << worst;
  EXPECT_LT(worst, 0.01f);
  EXPECT_TRUE(device.take_debug_messages().empty());
}

INSTANTIATE_TEST_SUITE_P(Backends, ScreenAdaptiveGLTest,
                         ::testing::Values(render::Backend::Gpu, render::Backend::Cpu), backend_name);

}  // namespace
