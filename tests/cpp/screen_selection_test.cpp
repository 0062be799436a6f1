// Section 5.2 on the CPU: eq. (4)-(6) with the surface-anchored pattern, the
// discontinuity buffer and the pull-push's anchored pyramid against their
// definitions (no GL; the pull-push itself: pull_push_test.cpp).
#include "core/pull_push.h"
#include "core/screen_selection.h"
#include "shaders/gpu_types.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <functional>
#include <limits>
#include <random>

namespace {

using namespace assm;

// An orthographic camera looking down -Z at the plane z = 0: `pixels`^2
// pixels over `width` metres, its left edge at x0.
gpu::FrameParams top_view(int pixels, float width, float x0 = 0.0f) {
  gpu::FrameParams f{};
  const float h = 0.5f * width;
  f.view = glm::translate(glm::mat4(1.0f), glm::vec3(-(x0 + h), -h, -5.0f));
  const glm::mat4 proj = glm::ortho(-h, h, -h, h, 0.1f, 10.0f);
  f.view_proj = proj * f.view;
  f.camera_pos = glm::vec4(x0 + h, h, 5.0f, 0.0f);
  f.camera_dir = glm::vec4(0, 0, -1, 0);
  f.size = glm::uvec4(uint32_t(pixels), uint32_t(pixels), 0, 0);
  f.screen = glm::vec4(0.5f * float(pixels) * proj[1][1], 0, 0, 0);
  return f;
}

// The pixels of the plane that selected_on_surface computes for s_scr.
std::vector<uint8_t> selection(const gpu::FrameParams& f, float s_scr, float x0 = 0.0f) {
  const int n = int(f.size.x);
  const float pixel = 1.0f / f.screen.x;
  std::vector<uint8_t> sel(size_t(n * n));
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const glm::vec3 x(x0 + (float(i) + 0.5f) * pixel, (float(j) + 0.5f) * pixel, 0.0f);
      sel[size_t(j * n + i)] = selected_on_surface(s_scr, 16.0f, 4, x, glm::vec3(0, 0, 1), f, i, j);
    }
  return sel;
}

int count(const std::vector<uint8_t>& v) { return int(std::count(v.begin(), v.end(), uint8_t(1))); }

// The computed pixels of an n x n selection in [lo, hi)^2.
int count_in(const std::vector<uint8_t>& v, int n, int lo, int hi) {
  int c = 0;
  for (int j = lo; j < hi; ++j)
    for (int i = lo; i < hi; ++i) c += v[size_t(j * n + i)];
  return c;
}

// Receivers whose surrounding samples could fall beyond the image are all
// computed: within 3 h pixels of its border (the pattern width h = 4).
constexpr int kBorder = 12;

TEST(SurfacePatternTest, DensityFallsAsTheSquareOfTheSpacing) {
  // 128 pixels over 4 m: a pixel is 1/32 m, a power of two, so cells and
  // pixels line up and each cell's centre lands in exactly one pixel.
  const gpu::FrameParams f = top_view(128, 4.0f);
  const int inner = (128 - 2 * kBorder) * (128 - 2 * kBorder);
  const auto in = [&](float s_scr) { return count_in(selection(f, s_scr), 128, kBorder, 128 - kBorder); };
  EXPECT_EQ(count(selection(f, 15.9f)), 128 * 128);     // below s_min: every pixel
  // A checkerboard of single pixels would be too fine for its cells to own
  // the pixels their centres land in: the next lattice, 2x2 cells.
  EXPECT_EQ(in(16.0f * std::sqrt(2.0f)), inner / 4);
  EXPECT_EQ(in(16.0f * 2.0f), inner / 4);               // every second pixel each way
  EXPECT_EQ(in(16.0f * 2.0f * std::sqrt(2.0f)), inner / 8);  // the checkerboard of 2x2 cells
  EXPECT_EQ(in(16.0f * 4.0f), inner / 16);              // every fourth
  EXPECT_EQ(in(1000.0f), inner / 16);                   // at most the pattern width h = 4
  // The receivers next to the border are computed: their surrounding
  // samples lie beyond it.
  const auto all = selection(f, 64.0f);
  for (int t = 0; t < 128; ++t) {
    EXPECT_TRUE(all[size_t(t)] && all[size_t(127 * 128 + t)] && all[size_t(t * 128)] && all[size_t(t * 128 + 127)]) << t;
  }
}

TEST(SurfacePatternTest, ACameraPanLeavesTheComputedReceiversWhereTheyAre) {
  // Moved right by 3 whole pixels, the camera computes the same receivers:
  // its pixel i is the first view's i + 3 (the screen pattern would move
  // with the screen, and a receiver computed in one frame would be
  // interpolated in the next). Away from the border bands, which move.
  const float pixel = 4.0f / 128.0f;
  for (float s_scr : {32.0f, 45.0f, 64.0f, 100.0f}) {
    const auto a = selection(top_view(128, 4.0f), s_scr);
    const auto b = selection(top_view(128, 4.0f, 3.0f * pixel), s_scr, 3.0f * pixel);
    int moved = 0, sparse = 0;
    for (int j = kBorder; j < 128 - kBorder; ++j)
      for (int i = kBorder; i + 3 < 128 - kBorder; ++i) {
        moved += a[size_t(j * 128 + i + 3)] != b[size_t(j * 128 + i)];
        sparse += !b[size_t(j * 128 + i)];
      }
    EXPECT_EQ(moved, 0) << s_scr;
    EXPECT_GT(sparse, 0) << s_scr;
  }
}

TEST(SurfacePatternTest, ASpacingInWorldUnitsDoesNotChangeWithTheZoom) {
  // The same penumbra (s_obj |n . v|: s_scr / eta) seen with pixels twice
  // as large: half the screen size, the same cells, so the same number of
  // computed receivers over the same part of the plane, away from both
  // views' border bands: near pixels [24, 104), far ones [12, 52).
  const gpu::FrameParams near_view = top_view(128, 4.0f), far_view = top_view(128, 8.0f);
  const float s_obj = 64.0f / near_view.screen.x;
  const int a = count_in(selection(near_view, s_obj * near_view.screen.x), 128, 24, 104);
  const int b = count_in(selection(far_view, s_obj * far_view.screen.x), 128, 12, 52);
  EXPECT_EQ(a, 80 * 80 / 16);
  EXPECT_EQ(b, a);
}

TEST(SurfacePatternTest, TheCellsFollowThePenumbraOnTheSurface) {
  // The same penumbra on a plane facing the camera and on one tilted by 60
  // degrees (|n . v| = 1/2): eq. (5)'s s_scr halves, the penumbra's width
  // on the surface does not, and neither do the cells (s_obj / s_min).
  const gpu::FrameParams f = top_view(128, 4.0f);
  const glm::vec3 x(2.0f, 2.0f, 0.0f), facing(0, 0, 1), tilted(std::sin(1.0472f), 0.0f, std::cos(1.0472f));
  const SurfaceLattice a = surface_lattice(48.0f, 16.0f, 4, x, facing, f);
  const SurfaceLattice b = surface_lattice(24.0f, 16.0f, 4, x, tilted, f);
  ASSERT_FALSE(a.dense());
  EXPECT_EQ(a.k, b.k);
  EXPECT_EQ(a.cell, b.cell);
  // A narrower penumbra on the tilted plane: cells of s_obj / s_min would
  // be thinner than sqrt(2) pixels across the tilt, too thin to own the
  // pixels their centres land in, so they grow until they are not.
  const float pixel = 1.0f / f.screen.x;
  const SurfaceLattice c = surface_lattice(20.0f, 16.0f, 4, x, tilted, f);
  ASSERT_FALSE(c.dense());
  // (s = 1.25: 2.5 pixels on the surface round up to the checkerboard of
  // 2-pixel cells, 1 pixel across the tilt; the next lattice has 4-pixel
  // cells, 2 across it.)
  EXPECT_FLOAT_EQ(c.cell, 4.0f * pixel);
  EXPECT_FALSE(c.checker);
  // At a grazing angle that would take more than the pattern width between
  // samples: the lattice stays within it (and the pull-push fills around
  // the cells whose samples do not own their pixels).
  const glm::vec3 grazing(std::sin(1.45f), 0.0f, std::cos(1.45f));
  const SurfaceLattice g = surface_lattice(48.0f, 16.0f, 4, x, grazing, f);
  ASSERT_FALSE(g.dense());
  EXPECT_LE(std::exp2(0.5f * float(g.k)), std::sqrt(2.0f) * 4.0f * pixel);
}

// The selection of a plane with a linear ramp of visibility: samples take
// the ramp at their cells' centres, gaps weight 0.
struct RampImage {
  gpu::FrameParams frame;
  std::vector<glm::vec4> position, normal;
  std::vector<float> v, weight;
  std::vector<int> k;
  static float ramp(const glm::vec3& p) { return 0.2f + 0.1f * p.x - 0.05f * p.y; }
  RampImage(const gpu::FrameParams& f, float s_scr, const glm::vec3& n, float z0)
      : frame(f), position(f.size.x * f.size.y), normal(position.size(), glm::vec4(n, 0.0f)),
        v(position.size()), weight(position.size()), k(position.size()) {
    const int w = int(f.size.x);
    const float pixel = 1.0f / f.screen.x;
    for (int j = 0; j < int(f.size.y); ++j)
      for (int i = 0; i < w; ++i) {
        const size_t o = size_t(j * w + i);
        // The plane through (0, 0, z0) with normal n, under the pixel's centre.
        const float px = glm::vec3(glm::inverse(f.view)[3]).x - 0.5f * float(w) * pixel + (float(i) + 0.5f) * pixel;
        const float py = (float(j) + 0.5f) * pixel;
        const glm::vec3 x(px, py, z0 - (n.x * px + n.y * py) / n.z);
        position[o] = glm::vec4(x, 1.0f);
        const SurfaceSelection sel = select_on_surface(s_scr, 16.0f, 4, x, n, f, i, j);
        k[o] = sel.k;
        weight[o] = sel.computed ? 1.0f : 0.0f;
        v[o] = sel.computed ? ramp(sel.at) : -9.0f;
      }
  }
};

TEST(SurfaceLatticeTest, RebuildsALinearRampExactly) {
  // Square lattices and checkerboards, a facing and a tilted plane: every
  // pixel of a lattice away from the border gets the ramp at its own
  // receiver, whatever sample is its own or its neighbours'.
  for (const glm::vec3 n : {glm::vec3(0, 0, 1), glm::normalize(glm::vec3(0.3f, -0.4f, 1.0f))})
    for (float s_scr : {32.0f, 45.3f, 64.0f, 1000.0f}) {
      const RampImage im(top_view(128, 4.0f), s_scr, n, 0.5f);
      const LatticeImage li{&im.position, &im.normal, &im.v, &im.weight, &im.frame};
      int lattice = 0, rebuilt = 0;
      for (int j = kBorder; j < 128 - kBorder; ++j)
        for (int i = kBorder; i < 128 - kBorder; ++i) {
          const size_t o = size_t(j * 128 + i);
          if (im.k[o] == ASSM_NO_LATTICE) continue;
          ++lattice;
          float value = 0.0f;
          if (!lattice_value(li, im.k[o], i, j, value)) continue;
          ++rebuilt;
          EXPECT_NEAR(value, RampImage::ramp(glm::vec3(im.position[o])), 2e-6f) << i << "," << j;
        }
      EXPECT_GT(lattice, 5000) << s_scr;
      EXPECT_EQ(rebuilt, lattice) << s_scr;
    }
}

TEST(SurfaceLatticeTest, MissingSamplesAndOtherSurfacesAreNotUsed) {
  const RampImage im(top_view(128, 4.0f), 64.0f, glm::vec3(0, 0, 1), 0.0f);
  const LatticeImage li{&im.position, &im.normal, &im.v, &im.weight, &im.frame};
  // A gap in the middle and the sample pixels around it.
  const int i = 64, j = 64;
  const size_t o = size_t(j * 128 + i);
  ASSERT_NE(im.k[o], ASSM_NO_LATTICE);
  float value = 0.0f;
  ASSERT_TRUE(lattice_value(li, im.k[o], i, j, value));
  std::vector<size_t> used;
  for (size_t q = 0; q < im.v.size(); ++q)
    if (im.weight[q] > 0.0f && std::abs(int(q % 128) - i) < 12 && std::abs(int(q / 128) - j) < 12) {
      RampImage changed = im;
      changed.v[q] += 1.0f;
      const LatticeImage lc{&changed.position, &changed.normal, &changed.v, &changed.weight, &changed.frame};
      float moved = 0.0f;
      ASSERT_TRUE(lattice_value(lc, im.k[o], i, j, moved));
      if (moved != value) used.push_back(q);
    }
  ASSERT_EQ(used.size(), 4u);  // the four surrounding samples, no other pixel
  // Without one of them, or with another surface (1 m above) in its pixel,
  // the pixel is left to the pull-push.
  RampImage missing = im;
  missing.weight[used[0]] = 0.0f;
  const LatticeImage lm{&missing.position, &missing.normal, &missing.v, &missing.weight, &missing.frame};
  EXPECT_FALSE(lattice_value(lm, im.k[o], i, j, value));
  RampImage occluded = im;
  occluded.position[used[1]].z += 1.0f;
  const LatticeImage lo{&occluded.position, &occluded.normal, &occluded.v, &occluded.weight, &occluded.frame};
  EXPECT_FALSE(lattice_value(lo, im.k[o], i, j, value));
}

TEST(ScreenSelectionTest, Equations4To6) {
  // Eq. (4): a 1 m light, occluder 2 m and receiver 3 m from it: 0.5 m.
  EXPECT_DOUBLE_EQ(penumbra_object_size(1.0, 3.0, 2.0), 0.5);
  // ... and from eq. (1)'s kernel: w_k = w_l r / (2 tan) (1/z_min - 1/z_p)
  // texels (1/2 - 1/3 with r = 600, tan = 0.5: 100 texels) gives it back.
  EXPECT_NEAR(kernel_penumbra_size(100.0, 3.0, 0.5, 600), 0.5, 1e-12);
  // Eq. (5): 0.5 m at 5 m with 600 px per unit at unit depth, facing: 60 px;
  // at 60 degrees from the view direction half of it.
  EXPECT_DOUBLE_EQ(penumbra_screen_size(0.5, 600.0, 5.0, 1.0), 60.0);
  EXPECT_NEAR(penumbra_screen_size(0.5, 600.0, 5.0, std::cos(M_PI / 3)), 30.0, 1e-9);
}

TEST(ScreenSelectionTest, TheWindowTakesTheSmallestPenumbraWithinTheRadius) {
  // Random sizes with +inf gaps, against the square's minimum by brute
  // force: whole image, in row bands (as the CPU backend runs it), at the
  // borders, and with the output in place of the input.
  const int w = 37, h = 23;
  constexpr float inf = std::numeric_limits<float>::infinity();
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(1.0f, 100.0f);
  std::vector<float> in(size_t(w * h));
  for (float& v : in) v = u(rng) < 30.0f ? inf : u(rng);
  for (const int radius : {0, 1, 2, 5}) {
    std::vector<float> tmp, out, banded, inplace = in;
    window_minimum(in, w, h, radius, tmp, out);
    const RowBands bands = [](int n, const std::function<void(int, int)>& f) {
      for (int y = 0; y < n; y += 4) f(y, std::min(n, y + 4));
    };
    window_minimum(in, w, h, radius, tmp, banded, bands);
    window_minimum(inplace, w, h, radius, tmp, inplace);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        float m = inf;
        for (int v = std::max(0, y - radius); v <= std::min(h - 1, y + radius); ++v)
          for (int q = std::max(0, x - radius); q <= std::min(w - 1, x + radius); ++q) m = std::min(m, in[size_t(v * w + q)]);
        const size_t i = size_t(y * w + x);
        ASSERT_EQ(out[i], m) << radius << " at " << x << "," << y;
        ASSERT_EQ(banded[i], m);
        ASSERT_EQ(inplace[i], m);
      }
  }
  // The window reaches as far as a lattice's widest spacing, the pattern
  // width; the discontinuity lines are widened by half of it.
  EXPECT_EQ(penumbra_window_radius(4), 4);
  EXPECT_EQ(discontinuity_radius(4), 2);
}

TEST(DiscontinuityTest, MarksDepthNormalAndCoverageEdgesWidened) {
  const int w = 40, h = 20;
  std::vector<float> depth(size_t(w * h)), normal(size_t(3 * w * h));
  // A tilted plane (smooth depth), a step in depth at x = 10, a crease in
  // normals at x = 20, no surface from x = 30.
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t i = size_t(y * w + x);
      depth[i] = x >= 30 ? 0.0f : 5.0f + 0.005f * float(x) + (x >= 10 ? 1.0f : 0.0f);
      normal[3 * i + 2] = 1.0f;
      if (x >= 20) normal[3 * i] = 1.0f, normal[3 * i + 2] = 0.0f;
    }
  const std::vector<uint8_t> none = discontinuity_mask(depth, normal, w, h, 0);
  const std::vector<uint8_t> wide = discontinuity_mask(depth, normal, w, h, 3);
  const auto at = [&](const std::vector<uint8_t>& m, int x) { return int(m[size_t(10 * w + x)]); };
  EXPECT_EQ(at(none, 5), 0);  // the tilted plane is smooth
  EXPECT_EQ(at(none, 9) + at(none, 10), 2);
  EXPECT_EQ(at(none, 19) + at(none, 20), 2);
  EXPECT_EQ(at(none, 29) + at(none, 30), 2);
  EXPECT_EQ(at(none, 15), 0);
  EXPECT_EQ(at(wide, 6), 1);  // 9 - 3
  EXPECT_EQ(at(wide, 5), 0);
  EXPECT_EQ(at(wide, 13), 1);  // 10 + 3
  EXPECT_EQ(at(wide, 14), 0);
}

TEST(PullPushTest, AnAnchoredPyramidMovesWithTheImage) {
  // Sparse samples, and the same image moved right by 3 pixels. With the
  // origin moved back by 3 the pyramid's grid moves with the image and the
  // gaps get the same values (away from the borders, which do not move);
  // with a fixed grid they do not.
  const int w = 96, h = 64, shift = 3;
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> U(0.0f, 1.0f);
  std::vector<float> v(size_t(w * h)), wt(v.size(), 0.0f);
  for (size_t i = 0; i < v.size(); ++i) {
    v[i] = U(rng);
    if (U(rng) < 0.25f) wt[i] = 1.0f;
  }
  std::vector<float> v2(v.size(), 0.5f), wt2(v.size(), 0.0f);
  for (int y = 0; y < h; ++y)
    for (int x = shift; x < w; ++x) {
      v2[size_t(y * w + x)] = v[size_t(y * w + x - shift)];
      wt2[size_t(y * w + x)] = wt[size_t(y * w + x - shift)];
    }
  const glm::ivec2 origin(7, 5);
  const auto difference = [&](glm::ivec2 o1, glm::ivec2 o2) {
    const std::vector<float> a = pull_push(v, wt, w, h, o1), b = pull_push(v2, wt2, w, h, o2);
    float d = 0.0f;
    for (int y = 16; y < h - 16; ++y)
      for (int x = 16; x < w - 16; ++x) d = std::max(d, std::abs(b[size_t(y * w + x + shift)] - a[size_t(y * w + x)]));
    return d;
  };
  EXPECT_LT(difference(origin, origin - glm::ivec2(shift, 0)), 1e-6f);
  EXPECT_GT(difference(glm::ivec2(0), glm::ivec2(0)), 1e-3f);
  // The origin keeps the world origin's image on one texel of the grid.
  const gpu::FrameParams f = top_view(128, 4.0f), g = top_view(128, 4.0f, 3.0f * 4.0f / 128.0f);
  const glm::ivec2 of = pull_push_origin(f.view_proj, 128, 128), og = pull_push_origin(g.view_proj, 128, 128);
  EXPECT_EQ((of.x - og.x + 64) % 64, (64 - 3) % 64);  // the image moved left by 3: its grid right by 3
  EXPECT_EQ(of.y, og.y);
}

}  // namespace
