// Section 4.1 contour rules: all 16 masks for t = -1, 0, 1 (no GL needed).
#include "core/contour.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <random>
#include <tuple>
#include <vector>

namespace {

using assm::block_sample_centre;
using assm::ContourEdge;

bool occ(unsigned m, int k) { return (m >> k) & 1u; }
float cross2(glm::vec2 u, glm::vec2 v) { return u.x * v.y - u.y * v.x; }

TEST(ContourTest, EveryMaskForEveryT) {
  for (unsigned m = 0; m < 16; ++m) {
    int crossings = 0;
    for (int k = 0; k < 4; ++k) crossings += occ(m, k) != occ(m, (k + 1) % 4);
    for (float t : {-1.0f, 0.0f, 1.0f}) {
      std::array<ContourEdge, 2> e;
      const int n = assm::contour_edges(m, t, e);
      ASSERT_EQ(n, crossings / 2) << "mask " << m;
      for (int i = 0; i < n; ++i) {
        const ContourEdge& ce = e[size_t(i)];
        // Holders are occluders; each end point sits on the border between
        // its holder o and a background neighbour b at (o+b)/2 + t(o-b)/2.
        for (auto [pt, h] : {std::pair{ce.a, ce.holder_a}, std::pair{ce.b, ce.holder_b}}) {
          ASSERT_TRUE(occ(m, h)) << "mask " << m;
          bool on_border = false;
          for (int b : {(h + 1) % 4, (h + 3) % 4}) {
            if (occ(m, b)) continue;
            const glm::vec2 o = block_sample_centre(h), bg = block_sample_centre(b);
            const glm::vec2 expect = 0.5f * (o + bg) + t * 0.5f * (o - bg);
            on_border |= glm::length(pt - expect) < 1e-6f;
          }
          EXPECT_TRUE(on_border) << "mask " << m << " t " << t;
        }
        // Orientation: every occluder sample of the edge's corner lies on the
        // right (checked at t = 0, where no edge is degenerate).
        if (t == 0.0f) {
          EXPECT_LT(cross2(ce.b - ce.a, block_sample_centre(ce.holder_a) - ce.a), 0.0f) << m;
          EXPECT_LT(cross2(ce.b - ce.a, block_sample_centre(ce.holder_b) - ce.a), 0.0f) << m;
          for (int k = 0; k < 4; ++k) {
            if (!occ(m, k) && n == 1) {
              EXPECT_GT(cross2(ce.b - ce.a, block_sample_centre(k) - ce.a), 0.0f) << m;
            }
          }
        }
      }
    }
  }
}

// Each end point's side is the one between its holder and a background
// sample, so that the two blocks sharing a side meet at the same point (the
// CPU walk's chains rely on it).
TEST(ContourTest, EndPointsNameTheSideTheyLieOn) {
  // Samples at the ends of side s: bottom 0-1, right 1-2, top 2-3, left 3-0.
  for (unsigned m = 0; m < 16; ++m)
    for (float t : {-1.0f, -0.3f, 0.0f, 0.5f, 1.0f}) {
      std::array<ContourEdge, 2> e;
      const int n = assm::contour_edges(m, t, e);
      for (int i = 0; i < n; ++i) {
        const ContourEdge& ce = e[size_t(i)];
        for (auto [pt, h, side] : {std::tuple{ce.a, ce.holder_a, ce.side_a}, std::tuple{ce.b, ce.holder_b, ce.side_b}}) {
          const int s0 = side, s1 = (side + 1) % 4;
          EXPECT_TRUE(h == s0 || h == s1) << "mask " << m;
          EXPECT_NE(occ(m, s0), occ(m, s1)) << "mask " << m << " side " << side;
          const float fixed = (side == assm::kBottom || side == assm::kLeft) ? -1.0f : 1.0f;
          EXPECT_EQ((side == assm::kLeft || side == assm::kRight) ? pt.x : pt.y, fixed) << "mask " << m;
        }
      }
    }
}

TEST(ContourTest, PaperFigure3Rule) {
  // m = 0111b: [1, (-1, -t, 0), (t, 1, 2)].
  std::array<ContourEdge, 2> e;
  ASSERT_EQ(assm::contour_edges(0x7, 0.5f, e), 1);
  EXPECT_EQ(e[0].a, glm::vec2(-1.0f, -0.5f));
  EXPECT_EQ(e[0].b, glm::vec2(0.5f, 1.0f));
  EXPECT_EQ(e[0].holder_a, 0);
  EXPECT_EQ(e[0].holder_b, 2);
}

TEST(ContourTest, SaddlesUseCentralSymmetry) {
  for (unsigned m : {0x5u, 0xAu}) {
    std::array<ContourEdge, 2> e;
    ASSERT_EQ(assm::contour_edges(m, 0.3f, e), 2);
    EXPECT_EQ(e[1].a, -e[0].a);
    EXPECT_EQ(e[1].b, -e[0].b);
    EXPECT_EQ(e[1].holder_a, (e[0].holder_a + 2) % 4);
  }
}

// Brute force: the occluder region as polygons walked along the block border
// (occluder corners and border crossings), saddles split into two corners,
// then an even-odd ray-crossing test.
bool brute_inside(unsigned m, float t, glm::vec2 q) {
  if (m == 15u) return true;
  std::vector<std::vector<glm::vec2>> polys;
  const auto crossing = [&](int a, int b) {
    const int o = occ(m, a) ? a : b, bg = occ(m, a) ? b : a;
    const glm::vec2 O = block_sample_centre(o), B = block_sample_centre(bg);
    return 0.5f * (O + B) + t * 0.5f * (O - B);
  };
  const bool saddle = m == 0x5u || m == 0xAu;
  if (saddle) {
    for (int k = 0; k < 4; ++k)
      if (occ(m, k)) polys.push_back({crossing((k + 3) % 4, k), block_sample_centre(k), crossing(k, (k + 1) % 4)});
  } else {
    std::vector<glm::vec2> p;
    for (int k = 0; k < 4; ++k) {
      if (occ(m, k)) p.push_back(block_sample_centre(k));
      if (occ(m, k) != occ(m, (k + 1) % 4)) p.push_back(crossing(k, (k + 1) % 4));
    }
    polys.push_back(p);
  }
  for (const auto& p : polys) {
    bool in = false;
    for (size_t i = 0, j = p.size() - 1; i < p.size(); j = i++)
      if ((p[i].y > q.y) != (p[j].y > q.y) &&
          q.x < (p[j].x - p[i].x) * (q.y - p[i].y) / (p[j].y - p[i].y) + p[i].x)
        in = !in;
    if (in) return true;
  }
  return false;
}

TEST(ContourTest, CentreInsideOutsideMatchesBruteForce) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> U(-0.999f, 0.999f);
  int checked = 0;
  for (unsigned m = 0; m < 16; ++m)
    for (float t : {-0.5f, 0.0f, 0.5f})
      for (int s = 0; s < 300; ++s) {
        const glm::vec2 q(U(rng), U(rng));
        EXPECT_EQ(assm::inside_contour(m, t, q), brute_inside(m, t, q)) << m << " t " << t;
        ++checked;
      }
  EXPECT_EQ(checked, 16 * 3 * 300);
}

}  // namespace
