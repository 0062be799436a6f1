#include "cpu/map_raster.h"

#include "core/large_buffer.h"
#include "cpu/raster.h"

#include <glm/mat4x4.hpp>

#include <algorithm>
#include <limits>

namespace assm::cpu {
namespace {

using raster::kTile;

struct ClipVertex {
  glm::vec4 clip;  // shadow clip space
  float z = 0.0f;  // linear depth z_s, interpolated as v_depth
};

ClipVertex lerp(const ClipVertex& i, const ClipVertex& o, float t) {
  return {i.clip + t * (o.clip - i.clip), i.z + t * (o.z - i.z)};
}

// A triangle set up for the texel loop: its window, and the planes of
// z_s / w and 1 / w over it, whose ratio is GL's perspective-correct
// v_depth.
struct Setup {
  raster::Window win;
  glm::dvec3 zw, iw;
};

bool set_up(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c, int n, Setup& s) {
  const ClipVertex* v[3] = {&a, &b, &c};
  glm::dvec2 p[3];
  double iw[3], zw[3];
  for (int k = 0; k < 3; ++k) {
    if (!(v[k]->clip.w > 0.0f)) return false;
    iw[k] = 1.0 / double(v[k]->clip.w);
    zw[k] = double(v[k]->z) * iw[k];
    p[k] = raster::to_window(v[k]->clip, n, n);
  }
  if (!raster::set_up(p, n, n, s.win)) return false;
  s.zw = s.win.plane(zw);
  s.iw = s.win.plane(iw);
  return true;
}

// Block b's triangles clipped and set up into `out`, their corners as
// shadow_map.vert sends them (per triangle: a task then needs nothing
// shared beyond the mesh).
void set_up_block(const Scene& scene, const gpu::LightParams& lp, int n, const raster::Block& b,
                  std::vector<Setup>& out) {
  const Instance& inst = scene.instances()[b.instance];
  const Mesh& mesh = scene.mesh(inst.mesh);
  const auto corner = [&](uint32_t v) {
    const glm::vec4 world = inst.world * glm::vec4(mesh.positions[v], 1.0f);
    return ClipVertex{lp.shadow_view_proj * world, -(lp.shadow_view * world).z};
  };
  for (uint32_t t = b.t0; t < b.t1; ++t) {
    const glm::uvec3 tri = mesh.triangles[t];
    std::array<ClipVertex, 12> buffers[2];
    const ClipVertex* poly = nullptr;
    const int m = raster::clip_triangle(corner(tri.x), corner(tri.y), corner(tri.z), buffers, poly);
    for (int k = 1; k + 1 < m; ++k) {
      Setup s;
      if (set_up(poly[0], poly[k], poly[k + 1], n, s)) out.push_back(s);
    }
  }
}

// Triangle s into the tile at (tx, ty) of the map's rows `depth`, a min per
// texel centre it covers.
void draw(const Setup& s, int tx, int ty, int n, float* depth) {
  const raster::TileSpan t = raster::in_tile(s.win, tx, ty);
  if (t.empty()) return;
  const glm::vec3 &e0 = t.e[0], &e1 = t.e[1], &e2 = t.e[2];
  const glm::vec3 zw = raster::at_tile(s.zw, tx, ty), iw = raster::at_tile(s.iw, tx, ty);
  for (int y = t.y0; y <= t.y1; ++y) {
    const float dy = float(y - ty);
    const float c0 = e0.y * dy + e0.z, c1 = e1.y * dy + e1.z, c2 = e2.y * dy + e2.z;
    const float cz = zw.y * dy + zw.z, cw = iw.y * dy + iw.z;
    float* row = depth + size_t(y) * size_t(n);
#pragma GCC ivdep
    for (int x = t.x0; x <= t.x1; ++x) {
      const float dx = float(x - tx);
      const bool inside = (e0.x * dx + c0 >= 0.0f) & (e1.x * dx + c1 >= 0.0f) & (e2.x * dx + c2 >= 0.0f);
      const float z = (zw.x * dx + cz) / (iw.x * dx + cw);
      const float old = row[x], nearer = z < old ? z : old;
      row[x] = inside ? nearer : old;  // no branch: GCC vectorises the loop
    }
  }
}

}  // namespace

struct ShadowMapRaster::Scratch {
  raster::Batches<Setup> batches;
  raster::Bins bins;
};

ShadowMapRaster::ShadowMapRaster() : scratch_(std::make_unique<Scratch>()) {}
ShadowMapRaster::~ShadowMapRaster() = default;

void ShadowMapRaster::execute(const Scene& scene, const gpu::LightParams& lp, int resolution,
                              std::vector<float>& depth, const TileRunner& run, const FrameToken& token) {
  const int n = resolution;
  reserve_large(depth, size_t(n) * size_t(n));
  depth.resize(size_t(n) * size_t(n));
  raster::Bins& bins = scratch_->bins;
  bool first = true;
  const auto casts = [](const Instance& i) { return i.cast_shadow; };
  const auto set_up = [&](const raster::Block& b, std::vector<Setup>& out) { set_up_block(scene, lp, n, b, out); };
  scratch_->batches.run(scene, casts, run, token, set_up, [&](const std::vector<const Setup*>& tris) {
    bins.reset(n, n);
    for (size_t k = 0; k < tris.size(); ++k) bins.add(tris[k]->win, std::uint32_t(k));
    bins.for_each(run, token, [&](int tx, int ty, const std::vector<std::uint32_t>& bin) {
      const int w = std::min(kTile, n - tx);
      for (int y = ty; first && y < std::min(ty + kTile, n); ++y)  // the pass's clear, while in cache
        std::fill_n(depth.data() + size_t(y) * size_t(n) + size_t(tx), w, std::numeric_limits<float>::infinity());
      for (const std::uint32_t k : bin) draw(*tris[k], tx, ty, n, depth.data());
    });
    first = false;
  });
}

}  // namespace assm::cpu
