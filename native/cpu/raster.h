#pragma once
// What the cores' two rasterisers share (cpu/map_raster.h for the shadow
// maps, cpu/gbuffer_raster.h for the camera's G-buffer): GL's clipping,
// its viewport transform, edge functions over pixel centres and the
// screen's tiles, each triangle binned to the tiles its box touches.
//
// Coverage is tested at pixel centres, inclusive on every edge and
// kEdgeSlack pixels beyond it, with shared edges clipped to the same
// points: a centre on an edge two triangles share takes both (the depth
// test keeps one), so that no centre falls between them.
#include "core/frame_control.h"
#include "core/scene.h"
#include "cpu/tiles.h"

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace assm::cpu::raster {

// Square tiles of the target, each one task: a tile's rows stay in the
// cache while its triangles are drawn into them.
constexpr int kTile = 64;
// Triangles are also clipped to |x|, |y| <= kGuard w (a guard band beyond
// the target, as GL's own), so that a vertex near the eye's plane cannot
// throw window coordinates so far that float loses the edges.
constexpr float kGuard = 2.0f;
// How far beyond its edges a triangle covers pixel centres, in pixels: far
// under GL's own rounding (llvmpipe snaps vertices to 1/256 of a pixel).
constexpr double kEdgeSlack = 1.0 / 4096.0;
// Triangles set up at a time: a scene of millions of triangles then holds
// a batch of them, not all, beside its meshes.
constexpr size_t kBatch = size_t(1) << 16;
// Triangles one task sets up (Batches below).
constexpr uint32_t kBlock = 2048;

// GL's clip volume: -w <= z <= w, and the guard band in x and y.
inline constexpr glm::vec4 kClipPlanes[6] = {{0, 0, 1, 1},        {0, 0, -1, 1},      {1, 0, 0, kGuard},
                                             {-1, 0, 0, kGuard}, {0, 1, 0, kGuard}, {0, -1, 0, kGuard}};

// Sutherland-Hodgman against the plane dot(plane, clip) >= 0, for a vertex
// type V with a `clip` position and lerp(inside, outside, t). A crossing
// edge's point is found from its inside end whichever way the polygon runs
// along it, so that two triangles sharing the edge (which run along it in
// opposite directions) clip it to the same point, to the bit: no crack
// between them.
template <class V>
int clip_polygon(const V* in, int n, const glm::vec4& plane, V* out) {
  int m = 0;
  for (int k = 0; k < n; ++k) {
    const V& a = in[k];
    const V& b = in[(k + 1) % n];
    const float da = glm::dot(plane, a.clip), db = glm::dot(plane, b.clip);
    if (da >= 0.0f) out[m++] = a;
    if ((da >= 0.0f) != (db >= 0.0f)) {
      const bool a_in = da >= 0.0f;
      const float di = a_in ? da : db, dout = a_in ? db : da;
      out[m++] = lerp(a_in ? a : b, a_in ? b : a, di / (di - dout));
    }
  }
  return m;
}

// Triangle (a, b, c) clipped to kClipPlanes, between two buffers of up to
// 3 + 6 vertices; only by the planes a corner lies beyond (a plane all
// three are inside keeps the triangle as it is). Returns the polygon's
// vertex count (under 3: nothing left) and points `poly` at it.
template <class V>
int clip_triangle(const V& a, const V& b, const V& c, std::array<V, 12> (&buffers)[2], const V*& poly) {
  V* p = buffers[0].data();
  p[0] = a, p[1] = b, p[2] = c;
  int m = 3;
  for (const glm::vec4& plane : kClipPlanes) {
    if (m == 3 && glm::dot(plane, p[0].clip) >= 0.0f && glm::dot(plane, p[1].clip) >= 0.0f &&
        glm::dot(plane, p[2].clip) >= 0.0f)
      continue;
    V* next = p == buffers[0].data() ? buffers[1].data() : buffers[0].data();
    m = clip_polygon(p, m, plane, next);
    p = next;
    if (m < 3) break;
  }
  poly = p;
  return m;
}

// GL's viewport transform of a clip position (w > 0): pixel i spans [i, i + 1).
inline glm::dvec2 to_window(const glm::vec4& clip, double width, double height) {
  const double iw = 1.0 / double(clip.w);
  return {(double(clip.x) * iw * 0.5 + 0.5) * width, (double(clip.y) * iw * 0.5 + 0.5) * height};
}

// A triangle over the window, in double: its edge functions normalised by
// its signed area (the screen-space barycentrics: >= 0 inside, either
// winding), each edge's slack, and the pixels whose centres its box holds,
// clamped to the target.
struct Window {
  std::array<glm::dvec3, 3> edge;  // (a, b, c): barycentric k = a x + b y + c
  std::array<double, 3> slack{};   // kEdgeSlack pixels, in barycentric k's units
  double area = 0.0;               // signed: > 0 counter-clockwise (GL's front face)
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;
  // The plane over the window through value v[k] at vertex k.
  glm::dvec3 plane(const double* v) const { return v[0] * edge[0] + v[1] * edge[1] + v[2] * edge[2]; }
};

// False for a triangle of no area (or NaN), or one that holds no centre.
inline bool set_up(const glm::dvec2 (&p)[3], int width, int height, Window& s) {
  s.area = (p[1].x - p[0].x) * (p[2].y - p[0].y) - (p[2].x - p[0].x) * (p[1].y - p[0].y);
  if (!(std::abs(s.area) > 0.0)) return false;
  for (int k = 0; k < 3; ++k) {
    // Barycentric k: the edge opposite vertex k, positive towards it.
    const glm::dvec2 &q = p[(k + 1) % 3], &r = p[(k + 2) % 3];
    glm::dvec3& e = s.edge[size_t(k)];
    e = glm::dvec3(q.y - r.y, r.x - q.x, q.x * r.y - r.x * q.y) / s.area;
    // A centre on an edge two triangles share (each normalises it by its
    // own area, and rounds it in float) could fall outside both.
    s.slack[size_t(k)] = kEdgeSlack * std::sqrt(e.x * e.x + e.y * e.y);
  }
  const glm::dvec2 lo = glm::min(p[0], glm::min(p[1], p[2])), hi = glm::max(p[0], glm::max(p[1], p[2]));
  // Pixel i's centre i + 0.5 lies in [lo, hi].
  s.x0 = int(std::max(std::ceil(lo.x - 0.5), 0.0));
  s.y0 = int(std::max(std::ceil(lo.y - 0.5), 0.0));
  s.x1 = int(std::min(std::floor(hi.x - 0.5), double(width - 1)));
  s.y1 = int(std::min(std::floor(hi.y - 0.5), double(height - 1)));
  return s.x0 <= s.x1 && s.y0 <= s.y1;
}

// A plane over the window in float, taken at a tile's first pixel centre
// (tx + 0.5, ty + 0.5): the loop over the tile then adds terms of the
// tile's size only. `extra` widens an edge by its slack.
inline glm::vec3 at_tile(const glm::dvec3& e, int tx, int ty, double extra = 0.0) {
  return {float(e.x), float(e.y), float(e.x * (tx + 0.5) + e.y * (ty + 0.5) + e.z + extra)};
}

// A window's pixels within the tile at (tx, ty), and its edges taken
// there (at_tile), each widened by its slack.
struct TileSpan {
  int x0 = 0, x1 = -1, y0 = 0, y1 = -1;
  std::array<glm::vec3, 3> e;
  bool empty() const { return x0 > x1 || y0 > y1; }
};

inline TileSpan in_tile(const Window& w, int tx, int ty) {
  TileSpan t;
  t.x0 = std::max(w.x0, tx), t.x1 = std::min(w.x1, tx + kTile - 1);
  t.y0 = std::max(w.y0, ty), t.y1 = std::min(w.y1, ty + kTile - 1);
  for (size_t k = 0; k < 3; ++k) t.e[k] = at_tile(w.edge[k], tx, ty, w.slack[k]);
  return t;
}

// A run of one instance's triangles [t0, t1) (in the order its
// rasteriser draws them), set up by one task.
struct Block {
  uint32_t instance = 0, t0 = 0, t1 = 0;
};

// The triangles of the scene's instances that `take` accepts, in scene
// order, a batch of at most kBatch at a time: each batch's blocks set up
// in parallel (set_up(block, out) appends a block's set-up triangles to
// `out`, one vector per block, kept from batch to batch), then draw(tris)
// with the batch's set-up triangles in order. Set up on one thread, the
// 5k triangles of a 2048^2 map took 0.2 ms, a mesh of a million 90 ms.
// draw is called at least once (an empty batch where nothing is taken).
template <class Tri>
class Batches {
 public:
  template <class Take, class SetUp, class Draw>
  void run(const Scene& scene, const Take& take, const TileRunner& runner, const FrameToken& token,
           const SetUp& set_up, const Draw& draw) {
    blocks_.clear();
    size_t held = 0;
    const auto flush = [&] {
      if (set_up_.size() < blocks_.size()) set_up_.resize(blocks_.size());
      runner.for_each(
          int(blocks_.size()),
          [&](int b0, int b1) {
            for (int b = b0; b < b1; ++b) {
              set_up_[size_t(b)].clear();
              set_up(blocks_[size_t(b)], set_up_[size_t(b)]);
            }
          },
          token);
      tris_.clear();
      for (size_t b = 0; b < blocks_.size(); ++b)
        for (const Tri& t : set_up_[b]) tris_.push_back(&t);
      draw(tris_);
      blocks_.clear();
      held = 0;
    };
    const std::vector<Instance>& instances = scene.instances();
    for (uint32_t i = 0; i < uint32_t(instances.size()); ++i) {
      if (!take(instances[i])) continue;
      const uint32_t n = uint32_t(scene.mesh(instances[i].mesh).triangles.size());
      for (uint32_t t0 = 0; t0 < n; t0 += kBlock) {
        const uint32_t t1 = std::min(n, t0 + kBlock);
        if (held + (t1 - t0) > kBatch) flush();
        blocks_.push_back({i, t0, t1});
        held += t1 - t0;
      }
    }
    flush();
  }

 private:
  std::vector<Block> blocks_;
  std::vector<std::vector<Tri>> set_up_;  // per block of the batch
  std::vector<const Tri*> tris_;          // the batch's, in order
};

// The tiles of a width x height target, and the triangles of a batch each
// one's box touches, in batch order.
struct Bins {
  int columns = 0, rows = 0;
  std::vector<std::vector<std::uint32_t>> tile;
  void reset(int width, int height) {
    columns = (width + kTile - 1) / kTile;
    rows = (height + kTile - 1) / kTile;
    tile.resize(size_t(columns) * size_t(rows));
    for (auto& b : tile) b.clear();
  }
  void add(const Window& s, std::uint32_t k) {
    for (int j = s.y0 / kTile; j <= s.y1 / kTile; ++j)
      for (int i = s.x0 / kTile; i <= s.x1 / kTile; ++i) tile[size_t(j) * size_t(columns) + size_t(i)].push_back(k);
  }
  // f(tile's first pixel x, y, its triangles) for every tile, in tasks.
  template <class F>
  void for_each(const TileRunner& run, const FrameToken& token, const F& f) const {
    run.for_each(
        columns * rows,
        [&](int t0, int t1) {
          for (int t = t0; t < t1; ++t) f((t % columns) * kTile, (t / columns) * kTile, tile[size_t(t)]);
        },
        token);
  }
};

}  // namespace assm::cpu::raster
