#include "cpu/gbuffer_raster.h"

#include "core/large_buffer.h"
#include "cpu/raster.h"

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <array>
#include <limits>
#include <iterator>
#include <map>

namespace assm::cpu {
namespace {

using raster::kTile;
constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

struct ClipVertex {
  glm::vec4 clip;
  glm::vec3 world, normal;  // v_world, v_normal
};

ClipVertex lerp(const ClipVertex& i, const ClipVertex& o, float t) {
  return {i.clip + t * (o.clip - i.clip), i.world + t * (o.world - i.world), i.normal + t * (o.normal - i.normal)};
}

// A triangle set up for the depth loop (its window and the plane of z / w
// over it) and for reading its attributes at the pixels it keeps.
struct Triangle {
  raster::Window win;
  glm::dvec3 z;
  std::array<glm::vec3, 3> world, normal;
  glm::dvec3 iw;     // 1 / w at each vertex: screen barycentrics to perspective-correct ones
  glm::vec3 facet;   // unit world normal of the triangle's plane (either side), or 0
  glm::vec4 albedo;
  bool flip = false;  // the normal turned: a back face, or a front face of a mirrored instance
  bool cast_shadow = true;
};

bool set_up(const ClipVertex* v, int width, int height, Triangle& s) {
  glm::dvec2 p[3];
  double iw[3], z[3];
  for (int k = 0; k < 3; ++k) {
    if (!(v[k].clip.w > 0.0f)) return false;
    iw[k] = 1.0 / double(v[k].clip.w);
    z[k] = double(v[k].clip.z) * iw[k];
    p[k] = raster::to_window(v[k].clip, width, height);
    s.world[size_t(k)] = v[k].world;
    s.normal[size_t(k)] = v[k].normal;
  }
  if (!raster::set_up(p, width, height, s.win)) return false;
  s.z = s.win.plane(z);
  s.iw = glm::dvec3(iw[0], iw[1], iw[2]);
  return true;
}

}  // namespace

struct GBufferRaster::Scratch {
  std::vector<float> depth;         // z / w of the nearest triangle so far (1: the clear)
  std::vector<std::uint32_t> kept;  // its index in the batch being drawn, or kNone
  raster::Batches<Triangle> batches;
  // Per mesh with materials: GL's draw order, kept while the mesh's
  // version stands (a mesh of a million triangles takes milliseconds).
  struct Order {
    uint64_t version = 0;
    std::vector<std::uint32_t> triangles;
  };
  uint64_t scene_uid = 0;
  std::map<std::uint32_t, Order> order;
  std::vector<std::uint32_t> count;
  raster::Bins bins;
};

GBufferRaster::GBufferRaster() : scratch_(std::make_unique<Scratch>()) {}
GBufferRaster::~GBufferRaster() = default;

namespace {

// The batch's triangles in tile (tx, ty): a depth test per pixel centre
// each covers (GL_LESS), the winner's index kept.
void draw(const std::vector<const Triangle*>& tris, const std::vector<std::uint32_t>& bin, int tx, int ty,
          int width, float* depth, std::uint32_t* kept) {
  for (const std::uint32_t k : bin) {
    const Triangle& s = *tris[k];
    const raster::TileSpan t = raster::in_tile(s.win, tx, ty);
    if (t.empty()) continue;
    const glm::vec3 &e0 = t.e[0], &e1 = t.e[1], &e2 = t.e[2];
    const glm::vec3 zp = raster::at_tile(s.z, tx, ty);
    for (int y = t.y0; y <= t.y1; ++y) {
      const float dy = float(y - ty);
      const float c0 = e0.y * dy + e0.z, c1 = e1.y * dy + e1.z, c2 = e2.y * dy + e2.z, cz = zp.y * dy + zp.z;
      float* d = depth + size_t(y) * size_t(width);
      std::uint32_t* id = kept + size_t(y) * size_t(width);
#pragma GCC ivdep
      for (int x = t.x0; x <= t.x1; ++x) {
        const float dx = float(x - tx);
        const bool inside = (e0.x * dx + c0 >= 0.0f) & (e1.x * dx + c1 >= 0.0f) & (e2.x * dx + c2 >= 0.0f);
        const float z = zp.x * dx + cz;
        const bool nearer = inside & (z < d[x]);
        d[x] = nearer ? z : d[x];  // no branch: GCC vectorises the loop
        id[x] = nearer ? k : id[x];
      }
    }
  }
}

// gbuffer.frag at pixel (x, y) of the triangle it keeps.
void shade(const Triangle& s, const gpu::FrameParams& frame, int x, int y, GBuffer& g, size_t i) {
  const glm::dvec3 c(x + 0.5, y + 0.5, 1.0);
  glm::dvec3 b(glm::dot(s.win.edge[0], c), glm::dot(s.win.edge[1], c), glm::dot(s.win.edge[2], c));
  b *= s.iw;
  b /= b.x + b.y + b.z;
  const glm::vec3 bf(b);
  const glm::vec3 world = bf.x * s.world[0] + bf.y * s.world[1] + bf.z * s.world[2];
  const glm::vec3 v_normal = bf.x * s.normal[0] + bf.y * s.normal[1] + bf.z * s.normal[2];
  const float nl = glm::length(v_normal);
  glm::vec3 n = nl > 0.0f ? v_normal / nl : s.facet;
  if (s.flip) n = -n;  // two-sided shading as in Cycles
  const glm::vec3 eye =
      frame.camera_pos.w > 0.0f ? glm::vec3(frame.camera_pos) - world : -glm::vec3(frame.camera_dir);
  glm::vec3 f = s.facet == glm::vec3(0.0f) ? n : s.facet;
  if (glm::dot(f, eye) < 0.0f) f = -f;
  // An object that casts no shadow does not shadow itself either.
  if (!(glm::dot(f, n) < float(ASSM_FACET_SAME_COS)) || !s.cast_shadow) f = n;
  g.position[i] = glm::vec4(world, 1.0f);
  g.normal[i] = glm::vec4(n, 0.0f);
  g.facet[i] = glm::vec4(f, 0.0f);
  g.albedo[i] = s.albedo;
}

// GL's draw order of a mesh's triangles: by material (a stable counting
// sort), as render/gpu_scene.cpp uploads them.
void material_order(const Mesh& mesh, std::vector<std::uint32_t>& count, std::vector<std::uint32_t>& order) {
  const std::uint32_t top = *std::max_element(mesh.material_indices.begin(), mesh.material_indices.end());
  count.assign(size_t(top) + 2, 0);
  for (const std::uint32_t m : mesh.material_indices) ++count[size_t(m) + 1];
  for (size_t m = 1; m < count.size(); ++m) count[m] += count[m - 1];
  order.resize(mesh.triangles.size());
  for (size_t t = 0; t < order.size(); ++t) order[count[mesh.material_indices[t]]++] = std::uint32_t(t);
}

// Block b's triangles (b.t0 to b.t1 in `order`, or in the mesh's order
// where it is null) clipped and set up into `out`, their corners as
// gbuffer.vert sends them.
void set_up_block(const Scene& scene, const gpu::FrameParams& frame, int width, int height, const raster::Block& b,
                  const std::vector<std::uint32_t>* order, std::vector<Triangle>& out) {
  const Instance& inst = scene.instances()[b.instance];
  const Mesh& mesh = scene.mesh(inst.mesh);
  const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(inst.world)));
  const bool mirrored = glm::determinant(glm::mat3(inst.world)) < 0.0f;
  const glm::vec4 grey(0.8f, 0.8f, 0.8f, 1.0f);  // render/gpu_scene.h's albedo past the scene's materials
  for (uint32_t i = b.t0; i < b.t1; ++i) {
    const std::uint32_t t = order ? (*order)[i] : i;
    glm::vec3 face;
    if (!face_normal(mesh, t, face)) continue;
    const glm::uvec3 tri = mesh.triangles[t];
    std::array<ClipVertex, 3> v;
    for (int k = 0; k < 3; ++k) {
      const glm::vec4 world = inst.world * glm::vec4(mesh.positions[tri[k]], 1.0f);
      v[size_t(k)] = {frame.view_proj * world, glm::vec3(world), normal_matrix * corner_normal(mesh, t, k, face)};
    }
    // The plane of the world triangle (the shader's dFdx x dFdy).
    const glm::dvec3 w0(v[0].world), cr = glm::cross(glm::dvec3(v[1].world) - w0, glm::dvec3(v[2].world) - w0);
    const double cl = glm::length(cr);
    const glm::vec3 facet = cl > 0.0 ? glm::vec3(cr / cl) : glm::vec3(0.0f);
    const std::uint32_t material = mesh.material_indices.empty() ? 0u : mesh.material_indices[t];
    const glm::vec4 albedo =
        material < scene.materials().size() ? glm::vec4(scene.materials()[material].albedo, 1.0f) : grey;
    std::array<ClipVertex, 12> buffers[2];
    const ClipVertex* poly = nullptr;
    const int m = raster::clip_triangle(v[0], v[1], v[2], buffers, poly);
    for (int k = 1; k + 1 < m; ++k) {
      const ClipVertex fan[3] = {poly[0], poly[k], poly[k + 1]};
      Triangle s;
      if (!set_up(fan, width, height, s)) continue;
      s.facet = facet;
      s.albedo = albedo;
      s.flip = (s.win.area > 0.0) == mirrored;  // gl_FrontFacing == u_mirrored: counter-clockwise is front
      s.cast_shadow = inst.cast_shadow;
      out.push_back(s);
    }
  }
}

}  // namespace

void GBufferRaster::execute(const Scene& scene, const gpu::FrameParams& frame, int width, int height, GBuffer& g,
                            const TileRunner& run, const FrameToken& token) {
  Scratch& sc = *scratch_;
  const size_t n = size_t(width) * size_t(height);
  for (auto* v : {&g.position, &g.normal, &g.facet, &g.albedo}) {
    reserve_large(*v, n);
    v->resize(n);
  }
  g.width = width;
  g.height = height;
  reserve_large(sc.depth, n);
  sc.depth.resize(n);
  reserve_large(sc.kept, n);
  sc.kept.resize(n);
  // The meshes' draw orders first: the blocks then read them in parallel.
  if (scene.uid() != sc.scene_uid) sc.order.clear();  // another scene: its ids mean other meshes
  sc.scene_uid = scene.uid();
  for (auto it = sc.order.begin(); it != sc.order.end();)
    it = scene.meshes().count(it->first) ? std::next(it) : sc.order.erase(it);
  for (const Instance& inst : scene.instances()) {
    const Mesh& mesh = scene.mesh(inst.mesh);
    if (!inst.camera_visible || mesh.material_indices.empty()) continue;
    Scratch::Order& o = sc.order[inst.mesh];
    if (o.triangles.empty() || o.version != mesh.version) material_order(mesh, sc.count, o.triangles);
    o.version = mesh.version;
  }
  bool first = true;
  const auto seen = [](const Instance& i) { return i.camera_visible; };
  const auto set_up = [&](const raster::Block& b, std::vector<Triangle>& out) {
    const Instance& inst = scene.instances()[b.instance];
    const bool sorted = !scene.mesh(inst.mesh).material_indices.empty();
    set_up_block(scene, frame, width, height, b, sorted ? &sc.order.at(inst.mesh).triangles : nullptr, out);
  };
  sc.batches.run(scene, seen, run, token, set_up, [&](const std::vector<const Triangle*>& tris) {
    sc.bins.reset(width, height);
    for (size_t k = 0; k < tris.size(); ++k) sc.bins.add(tris[k]->win, std::uint32_t(k));
    sc.bins.for_each(run, token, [&](int tx, int ty, const std::vector<std::uint32_t>& bin) {
      const int x1 = std::min(tx + kTile, width), y1 = std::min(ty + kTile, height);
      for (int y = ty; y < y1; ++y) {  // the pass's depth clear (first batch), no triangle kept yet
        const size_t row = size_t(y) * size_t(width), a = row + size_t(tx), b = row + size_t(x1);
        if (first) std::fill(sc.depth.data() + a, sc.depth.data() + b, 1.0f);
        std::fill(sc.kept.data() + a, sc.kept.data() + b, kNone);
      }
      draw(tris, bin, tx, ty, width, sc.depth.data(), sc.kept.data());
      for (int y = ty; y < y1; ++y)
        for (int x = tx; x < x1; ++x) {
          const size_t i = size_t(y) * size_t(width) + size_t(x);
          if (sc.kept[i] != kNone) {
            shade(*tris[sc.kept[i]], frame, x, y, g, i);
          } else if (first) {  // the pass's colour clear
            g.position[i] = g.normal[i] = g.facet[i] = g.albedo[i] = glm::vec4(0.0f);
          }
        }
    });
    first = false;
  });
}

}  // namespace assm::cpu
