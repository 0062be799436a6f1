#include "cpu/map_raster.h"

#include "core/large_buffer.h"

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace assm::cpu {
namespace {

// Square tiles of the map, each one task: a tile's rows stay in the cache
// while its triangles are drawn into them.
constexpr int kTile = 64;
// Triangles are also clipped to |x|, |y| <= kGuard w (a guard band beyond
// the map, as GL's own), so that a vertex near the light's plane cannot
// throw window coordinates so far that float loses the edges.
constexpr float kGuard = 2.0f;
// How far beyond its edges a triangle covers texel centres, in texels: far
// under GL's own rounding (llvmpipe snaps vertices to 1/256 of a texel).
constexpr double kEdgeSlack = 1.0 / 4096.0;

struct ClipVertex {
  glm::vec4 clip;  // shadow clip space
  float z = 0.0f;  // linear depth z_s, interpolated as v_depth
};

// A triangle set up for the texel loop, in double: its edge functions
// normalised by its area (the barycentrics: >= 0 inside), and the planes of
// z_s / w and 1 / w over the window, whose ratio is GL's perspective-
// correct v_depth.
struct Setup {
  std::array<glm::dvec3, 3> edge;  // (a, b, c): a x + b y + c
  glm::dvec3 zw, iw;
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;  // the texels whose centres its box holds, clamped to the map
};

// Sutherland-Hodgman against the plane dot(plane, clip) >= 0. A crossing
// edge's point is found from its inside end whichever way the polygon runs
// along it, so that two triangles sharing the edge (which run along it in
// opposite directions) clip it to the same point, to the bit: no crack
// between them.
int clip_polygon(const ClipVertex* in, int n, const glm::vec4& plane, ClipVertex* out) {
  int m = 0;
  for (int k = 0; k < n; ++k) {
    const ClipVertex& a = in[k];
    const ClipVertex& b = in[(k + 1) % n];
    const float da = glm::dot(plane, a.clip), db = glm::dot(plane, b.clip);
    if (da >= 0.0f) out[m++] = a;
    if ((da >= 0.0f) != (db >= 0.0f)) {
      const ClipVertex& i = da >= 0.0f ? a : b;  // the inside end
      const ClipVertex& o = da >= 0.0f ? b : a;
      const float di = da >= 0.0f ? da : db, dout = da >= 0.0f ? db : da;
      const float t = di / (di - dout);
      out[m++] = {i.clip + t * (o.clip - i.clip), i.z + t * (o.z - i.z)};
    }
  }
  return m;
}

bool set_up(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c, int n, Setup& s) {
  glm::dvec2 p[3];
  double iw[3], zw[3];
  const ClipVertex* v[3] = {&a, &b, &c};
  for (int k = 0; k < 3; ++k) {
    const double w = v[k]->clip.w;
    if (!(w > 0.0)) return false;
    iw[k] = 1.0 / w;
    zw[k] = double(v[k]->z) * iw[k];
    // GL's viewport transform: the map's texel i spans [i, i + 1).
    p[k] = (glm::dvec2(v[k]->clip) * iw[k] * 0.5 + 0.5) * double(n);
  }
  const double area = (p[1].x - p[0].x) * (p[2].y - p[0].y) - (p[2].x - p[0].x) * (p[1].y - p[0].y);
  if (!(std::abs(area) > 0.0)) return false;  // degenerate, or NaN
  s.zw = s.iw = glm::dvec3(0.0);
  for (int k = 0; k < 3; ++k) {
    // Barycentric k: the edge opposite vertex k, positive towards it
    // (either winding).
    const glm::dvec2 &q = p[(k + 1) % 3], &r = p[(k + 2) % 3];
    s.edge[size_t(k)] = glm::dvec3(q.y - r.y, r.x - q.x, q.x * r.y - r.x * q.y) / area;
    s.zw += zw[k] * s.edge[size_t(k)];
    s.iw += iw[k] * s.edge[size_t(k)];
  }
  // A texel centre on an edge two triangles share (each normalises it by
  // its own area, and rounds it in float) could fall outside both: each
  // edge takes the centres within kEdgeSlack texels beyond it too. Texels
  // covered twice keep the nearer depth (the pass's GL_MIN).
  for (glm::dvec3& e : s.edge) e.z += kEdgeSlack * std::sqrt(e.x * e.x + e.y * e.y);
  const glm::dvec2 lo = glm::min(p[0], glm::min(p[1], p[2])), hi = glm::max(p[0], glm::max(p[1], p[2]));
  // Texel i's centre i + 0.5 lies in [lo, hi].
  s.x0 = int(std::max(std::ceil(lo.x - 0.5), 0.0));
  s.y0 = int(std::max(std::ceil(lo.y - 0.5), 0.0));
  s.x1 = int(std::min(std::floor(hi.x - 0.5), double(n - 1)));
  s.y1 = int(std::min(std::floor(hi.y - 0.5), double(n - 1)));
  return s.x0 <= s.x1 && s.y0 <= s.y1;
}

// The casters' triangles in scene order, clipped and set up, a batch at a
// time: f(batch) with at most kBatch of them (a scene of millions of
// triangles then holds a batch, not all, beside its meshes).
constexpr size_t kBatch = size_t(1) << 16;

template <class F>
void for_each_batch(const Scene& scene, const gpu::LightParams& lp, int n, const F& f) {
  const glm::vec4 planes[] = {{0, 0, 1, 1},        {0, 0, -1, 1},       {1, 0, 0, kGuard},
                              {-1, 0, 0, kGuard}, {0, 1, 0, kGuard}, {0, -1, 0, kGuard}};
  std::vector<Setup> batch;
  batch.reserve(kBatch + 8);
  std::vector<ClipVertex> corners;
  for (const Instance& inst : scene.instances()) {
    if (!inst.cast_shadow) continue;
    const Mesh& mesh = scene.mesh(inst.mesh);
    corners.resize(mesh.positions.size());
    for (size_t i = 0; i < corners.size(); ++i) {  // as shadow_map.vert
      const glm::vec4 world = inst.world * glm::vec4(mesh.positions[i], 1.0f);
      corners[i] = {lp.shadow_view_proj * world, -(lp.shadow_view * world).z};
    }
    for (const glm::uvec3& t : mesh.triangles) {
      // Up to 3 + 6 vertices after the six planes, clipped from one buffer
      // into the other; only by the planes a corner lies beyond (a plane
      // all three are inside keeps the polygon as it is).
      std::array<ClipVertex, 12> buffers[2];
      ClipVertex* poly = buffers[0].data();
      poly[0] = corners[t.x], poly[1] = corners[t.y], poly[2] = corners[t.z];
      int m = 3;
      for (const glm::vec4& plane : planes) {
        const bool inside = glm::dot(plane, poly[0].clip) >= 0.0f && glm::dot(plane, poly[1].clip) >= 0.0f &&
                            glm::dot(plane, poly[2].clip) >= 0.0f;
        if (m == 3 && inside) continue;
        ClipVertex* next = poly == buffers[0].data() ? buffers[1].data() : buffers[0].data();
        m = clip_polygon(poly, m, plane, next);
        poly = next;
        if (m < 3) break;
      }
      for (int k = 1; k + 1 < m; ++k) {
        Setup s;
        if (set_up(poly[0], poly[k], poly[k + 1], n, s)) batch.push_back(s);
      }
      if (batch.size() >= kBatch) {
        f(batch);
        batch.clear();
      }
    }
  }
  f(batch);  // the last, or the only one (empty where nothing casts: the clear alone)
}

// Triangle s into the tile at (tx, ty) of the map's rows `depth`, a min per
// texel centre it covers. The planes are taken at the tile's origin, so the
// float loop adds terms of the tile's size only.
void draw(const Setup& s, int tx, int ty, int n, float* depth) {
  const int x0 = std::max(s.x0, tx), x1 = std::min(s.x1, tx + kTile - 1);
  const int y0 = std::max(s.y0, ty), y1 = std::min(s.y1, ty + kTile - 1);
  if (x0 > x1 || y0 > y1) return;
  const auto at = [&](const glm::dvec3& e) {
    return glm::vec3(float(e.x), float(e.y), float(e.x * (tx + 0.5) + e.y * (ty + 0.5) + e.z));
  };
  const glm::vec3 e0 = at(s.edge[0]), e1 = at(s.edge[1]), e2 = at(s.edge[2]), zw = at(s.zw), iw = at(s.iw);
  for (int y = y0; y <= y1; ++y) {
    const float dy = float(y - ty);
    const float c0 = e0.y * dy + e0.z, c1 = e1.y * dy + e1.z, c2 = e2.y * dy + e2.z;
    const float cz = zw.y * dy + zw.z, cw = iw.y * dy + iw.z;
    float* row = depth + size_t(y) * size_t(n);
#pragma GCC ivdep
    for (int x = x0; x <= x1; ++x) {
      const float dx = float(x - tx);
      const bool inside = (e0.x * dx + c0 >= 0.0f) & (e1.x * dx + c1 >= 0.0f) & (e2.x * dx + c2 >= 0.0f);
      const float z = (zw.x * dx + cz) / (iw.x * dx + cw);
      const float old = row[x], nearer = z < old ? z : old;
      row[x] = inside ? nearer : old;  // no branch: GCC vectorises the loop
    }
  }
}

}  // namespace

void rasterise_shadow_map(const Scene& scene, const gpu::LightParams& lp, int resolution, std::vector<float>& depth,
                          const TileRunner& run, const FrameToken& token) {
  const int n = resolution, tiles = (n + kTile - 1) / kTile;
  reserve_large(depth, size_t(n) * size_t(n));
  depth.resize(size_t(n) * size_t(n));
  std::vector<std::vector<std::uint32_t>> bins(size_t(tiles) * size_t(tiles));  // each tile's triangles
  bool first = true;
  for_each_batch(scene, lp, n, [&](const std::vector<Setup>& tris) {
    for (auto& bin : bins) bin.clear();
    for (size_t k = 0; k < tris.size(); ++k) {
      const Setup& s = tris[k];
      for (int j = s.y0 / kTile; j <= s.y1 / kTile; ++j)
        for (int i = s.x0 / kTile; i <= s.x1 / kTile; ++i)
          bins[size_t(j) * size_t(tiles) + size_t(i)].push_back(std::uint32_t(k));
    }
    run.for_each(
        tiles * tiles,
        [&](int t0, int t1) {
          for (int t = t0; t < t1; ++t) {
            const int tx = (t % tiles) * kTile, ty = (t / tiles) * kTile;
            const int w = std::min(kTile, n - tx);
            for (int y = ty; first && y < std::min(ty + kTile, n); ++y)  // the pass's clear, while in cache
              std::fill_n(depth.data() + size_t(y) * size_t(n) + size_t(tx), w,
                          std::numeric_limits<float>::infinity());
            for (const std::uint32_t k : bins[size_t(t)]) draw(tris[k], tx, ty, n, depth.data());
          }
        },
        token);
    first = false;
  });
}

}  // namespace assm::cpu
