// The CPU backend's passes on images built in code (no GL context; in the
// GL test binary because the CPU passes link with the renderer).
#include "core/surface_lattice.h"
#include "cpu/passes.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace {

using namespace assm;

// An orthographic camera looking down -Z at a tilted plane through z = 0.5:
// its G-buffer, and section 5.2's selection on it for s_scr (core tests:
// screen_selection_test.cpp), samples holding a ramp of visibility.
struct Plane {
  static constexpr int kSize = 96;
  gpu::FrameParams frame{};
  cpu::GBuffer g;
  cpu::VBuffer v;
  Plane(float s_scr, float shift) {
    const float h = 2.0f;
    frame.view = glm::translate(glm::mat4(1.0f), glm::vec3(-h - shift, -h, -5.0f));
    const glm::mat4 proj = glm::ortho(-h, h, -h, h, 0.1f, 10.0f);
    frame.view_proj = proj * frame.view;
    frame.camera_pos = glm::vec4(h + shift, h, 5.0f, 0.0f);
    frame.camera_dir = glm::vec4(0, 0, -1, 0);
    frame.size = glm::uvec4(kSize, kSize, 0, 0);
    frame.screen = glm::vec4(0.5f * float(kSize) * proj[1][1], 0, 0, 0);
    const glm::vec3 n = glm::normalize(glm::vec3(0.3f, -0.4f, 1.0f));
    g.width = g.height = kSize;
    const size_t count = g.pixels();
    g.position.resize(count);
    g.normal.assign(count, glm::vec4(n, 0.0f));
    g.facet = g.normal;
    g.albedo.assign(count, glm::vec4(1.0f));
    v.clear(count, false);
    const float pixel = 1.0f / frame.screen.x;
    for (int j = 0; j < kSize; ++j)
      for (int i = 0; i < kSize; ++i) {
        const size_t o = size_t(j * kSize + i);
        const float px = shift + (float(i) + 0.5f) * pixel, py = (float(j) + 0.5f) * pixel;
        const glm::vec3 x(px, py, 0.5f - (n.x * px + n.y * py) / n.z);
        g.position[o] = glm::vec4(x, 1.0f);
        const SurfaceSelection sel = select_on_surface(s_scr, 16.0f, 4, x, n, frame, i, j);
        v.lattice[o] = int16_t(sel.k);
        v.weight[o] = sel.computed ? 1.0f : 0.0f;
        v.v[o] = sel.computed ? 0.2f + 0.1f * sel.at.x - 0.05f * sel.at.y : -9.0f;
      }
  }
};

bool same_bits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

// A split light's parts reconstruct with the stencils the first part kept
// (SurfaceReconstructionPass's `keep`): each part's image is the one a pass
// that keeps nothing gives, to the bit, with other values, other computed
// samples and some pixels on another lattice; and a new frame's G-buffer
// is not rebuilt with the last frame's stencils.
TEST(CpuPassesTest, KeptLatticeStencilsRebuildTheSameImages) {
  const cpu::TileRunner runner(2);
  const FrameToken token;
  cpu::SurfaceReconstructionPass kept, fresh;
  for (const float shift : {0.0f, 0.37f}) {  // two frames, the camera moved
    const Plane first(64.0f, shift);
    kept.begin_frame();
    fresh.begin_frame();
    for (int part = 0; part < 3; ++part) {
      Plane in = first;
      for (size_t o = 0; o < in.v.v.size(); ++o) {
        if (in.v.weight[o] > 0.0f) in.v.v[o] += 0.01f * float(part);
        if (part == 1 && o % 13 == 0) in.v.weight[o] = 0.0f;  // a sample this part did not compute
        if (part == 2 && (o / Plane::kSize) % 5 == 0 && in.v.lattice[o] != ASSM_NO_LATTICE)
          in.v.lattice[o] = int16_t(in.v.lattice[o] + 1);  // another lattice there
      }
      cpu::VBuffer a = in.v, b = in.v;
      const uint64_t gaps_a = kept.execute(in.g, in.frame, a, part < 2, runner, token);
      const uint64_t gaps_b = fresh.execute(in.g, in.frame, b, false, runner, token);
      EXPECT_EQ(gaps_a, gaps_b) << shift << " part " << part;
      EXPECT_TRUE(same_bits(a.v, b.v)) << shift << " part " << part;
      EXPECT_TRUE(same_bits(a.weight, b.weight)) << shift << " part " << part;
      size_t rebuilt = 0;
      for (size_t o = 0; o < a.v.size(); ++o) rebuilt += in.v.weight[o] == 0.0f && a.weight[o] == 1.0f;
      EXPECT_GT(rebuilt, 4000u) << shift << " part " << part;  // the lattice's pixels were rebuilt
    }
  }
}

}  // namespace
