#include "core/shadow_fit.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace assm {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
// Instances beyond this count are not bounded one by one (their reach is
// taken from the scene's nearest depth instead), to keep the fit cheap.
constexpr size_t kMaxFittedInstances = 20000;

// A half-space a.p + b <= 0 in light space.
struct HalfSpace {
  glm::vec3 a;
  float b;
};

// The window's pyramid (perspective) or prism (orthographic) between the
// depths z_near and z_far; depth d = -z.
std::array<HalfSpace, 6> window_region(glm::vec2 lo, glm::vec2 hi, bool ortho, float z_near, float z_far) {
  if (ortho)
    return {{{{1, 0, 0}, -hi.x}, {{-1, 0, 0}, lo.x}, {{0, 1, 0}, -hi.y}, {{0, -1, 0}, lo.y},
             {{0, 0, 1}, z_near}, {{0, 0, -1}, -z_far}}};
  // x <= hi.x d  <=>  x + hi.x z <= 0, and so on.
  return {{{{1, 0, hi.x}, 0}, {{-1, 0, -lo.x}, 0}, {{0, 1, hi.y}, 0}, {{0, -1, -lo.y}, 0},
           {{0, 0, 1}, z_near}, {{0, 0, -1}, -z_far}}};
}

// Liang-Barsky: the part [t0, t1] of p0 + t (p1 - p0), t in [0, 1], inside
// every half-space; false when empty.
template <class Planes>
bool clip(const glm::vec3& p0, const glm::vec3& p1, const Planes& planes, float& t0, float& t1) {
  t0 = 0.0f;
  t1 = 1.0f;
  const glm::vec3 d = p1 - p0;
  for (const HalfSpace& h : planes) {
    const float f0 = glm::dot(h.a, p0) + h.b, df = glm::dot(h.a, d);
    if (std::abs(df) < 1e-20f) {
      if (f0 > 0.0f) return false;
      continue;
    }
    const float t = -f0 / df;
    if (df > 0.0f) t1 = std::min(t1, t);
    else t0 = std::max(t0, t);
    if (t0 > t1) return false;
  }
  return true;
}

glm::vec3 corner(const Bounds& b, int c) {
  return {(c & 1) ? b.hi.x : b.lo.x, (c & 2) ? b.hi.y : b.lo.y, (c & 4) ? b.hi.z : b.lo.z};
}

// Light-space depth range of the whole scene's instances (their boxes).
float scene_nearest_depth(const Scene& scene, const glm::mat4& view, float z_near) {
  float z = kInf;
  for (const Instance& inst : scene.instances()) {
    if (!inst.cast_shadow) continue;
    const Bounds& b = scene.mesh(inst.mesh).bounds;
    if (b.empty()) continue;
    for (int c = 0; c < 8; ++c) z = std::min(z, -(view * inst.world * glm::vec4(corner(b, c), 1.0f)).z);
  }
  return std::max(z, z_near);
}

}  // namespace

float nearest_depth_in_window(const glm::mat4& light_from_mesh, const Bounds& mesh_box, glm::vec2 lo,
                              glm::vec2 hi, bool ortho, float z_near, float z_far) {
  if (mesh_box.empty() || !(lo.x <= hi.x && lo.y <= hi.y)) return kInf;
  Bounds box = mesh_box;
  const float pad = 1e-5f * (glm::length(box.hi - box.lo) + 1e-3f);
  box.lo -= pad;
  box.hi += pad;
  const auto region = window_region(lo, hi, ortho, z_near, z_far);
  float best = kInf;
  const auto depth = [](const glm::vec3& p) { return -p.z; };

  // Box edges clipped to the region (their unclipped ends are the box's
  // corners inside it).
  glm::vec3 c[8];
  for (int k = 0; k < 8; ++k) c[k] = glm::vec3(light_from_mesh * glm::vec4(corner(box, k), 1.0f));
  for (int k = 0; k < 8; ++k)
    for (int axis = 1; axis <= 4; axis <<= 1) {
      if (k & axis) continue;
      float t0, t1;
      const glm::vec3 &a = c[k], &b = c[k | axis];
      if (clip(a, b, region, t0, t1)) best = std::min({best, depth(a + t0 * (b - a)), depth(a + t1 * (b - a))});
    }

  // The region's edges clipped to the box, in the box's space (an affine
  // map keeps the line parameter): the four side edges and the near cap's.
  const float det = glm::determinant(glm::mat3(light_from_mesh));
  if (!(std::abs(det) > 1e-30f)) {  // a flattened instance: fall back to its corners
    for (const glm::vec3& p : c) best = std::min(best, std::max(depth(p), z_near));
    return best;
  }
  const glm::mat4 mesh_from_light = glm::inverse(light_from_mesh);
  const std::array<HalfSpace, 6> slabs = {{{{1, 0, 0}, -box.hi.x}, {{-1, 0, 0}, box.lo.x},
                                           {{0, 1, 0}, -box.hi.y}, {{0, -1, 0}, box.lo.y},
                                           {{0, 0, 1}, -box.hi.z}, {{0, 0, -1}, box.lo.z}}};
  const glm::vec2 w[4] = {{lo.x, lo.y}, {hi.x, lo.y}, {hi.x, hi.y}, {lo.x, hi.y}};
  const auto at = [&](glm::vec2 q, float d) {
    return ortho ? glm::vec3(q, -d) : glm::vec3(q * d, -d);
  };
  for (int k = 0; k < 8; ++k) {
    const glm::vec3 p0 = k < 4 ? at(w[k], z_near) : at(w[k - 4], z_near);
    const glm::vec3 p1 = k < 4 ? at(w[k], z_far) : at(w[(k - 3) % 4], z_near);
    float t0, t1;
    const glm::vec3 m0(mesh_from_light * glm::vec4(p0, 1.0f)), m1(mesh_from_light * glm::vec4(p1, 1.0f));
    if (clip(m0, m1, slabs, t0, t1)) best = std::min({best, depth(p0 + t0 * (p1 - p0)), depth(p0 + t1 * (p1 - p0))});
  }
  return best;
}

glm::vec2 occluder_reach(glm::vec2 e, float z, float depth_max, bool ortho) {
  if (!(z < depth_max)) return glm::vec2(0.0f);
  return ortho ? e * (depth_max - z) : e * (1.0f / z - 1.0f / depth_max);
}

ShadowFrustum fit_to_receivers(const ShadowFrustum& scene_fit, const ReceiverWindow& w, const Scene& scene,
                               glm::vec2 e) {
  if (!scene_fit.valid || scene_fit.cube_face >= 0 || w.empty()) return scene_fit;
  const bool ortho = scene_fit.orthographic;
  const float H = scene_fit.half_extent;
  // Depths in the map: [z_near, z_far] (orthographic maps have no apex).
  const float z_near = ortho ? 0.0f : scene_fit.z_near;
  const float z_far = std::max(scene_fit.z_far, w.depth_max);
  const glm::vec2 lo = glm::max(w.lo, glm::vec2(-H)), hi = glm::min(w.hi, glm::vec2(H));
  if (!(lo.x <= hi.x && lo.y <= hi.y)) return scene_fit;

  // The reach R, tightened from "the whole map" by a fixed point: if every
  // occluder of a receiver projects within R of the window, its depth is at
  // least the nearest caster depth in the window widened by R, so the reach
  // of that depth bounds it again (each step keeps the bound conservative).
  glm::vec2 reach(2.0f * H);
  const bool per_instance = scene.instances().size() <= kMaxFittedInstances;
  if (e.x > 0.0f || e.y > 0.0f) {
    for (int iteration = 0; iteration < 4; ++iteration) {
      const glm::vec2 rlo = glm::max(lo - reach, glm::vec2(-H)), rhi = glm::min(hi + reach, glm::vec2(H));
      float z = kInf;
      if (per_instance) {
        for (const Instance& inst : scene.instances()) {
          if (!inst.cast_shadow) continue;
          z = std::min(z, nearest_depth_in_window(scene_fit.view * inst.world, scene.mesh(inst.mesh).bounds, rlo,
                                                  rhi, ortho, z_near, z_far));
        }
      } else {
        z = scene_nearest_depth(scene, scene_fit.view, z_near);
      }
      const glm::vec2 next = z == kInf ? glm::vec2(0.0f) : occluder_reach(e, std::max(z, z_near), w.depth_max, ortho);
      reach = glm::min(reach, next);
    }
  } else {
    reach = glm::vec2(0.0f);
  }

  // The kernel of eq. (1) around a receiver spans exactly this reach; 1%
  // more for rounding.
  glm::vec2 flo = lo - reach, fhi = hi + reach;
  ShadowFrustum f = scene_fit;
  if (ortho) {
    flo = glm::max(flo, glm::vec2(-H));
    fhi = glm::min(fhi, glm::vec2(H));
    const glm::vec2 mid = 0.5f * (flo + fhi);
    const float half = 0.5f * std::max(fhi.x - flo.x, fhi.y - flo.y) * 1.01f;
    if (!(half < H)) return scene_fit;
    f.half_extent = std::max(half, 1e-4f * H);
    f.view = glm::translate(glm::mat4(1.0f), glm::vec3(-mid, 0.0f)) * scene_fit.view;
    // Keep the projection's depth range; only its width changes.
    f.projection[0][0] = 1.0f / f.half_extent;
    f.projection[1][1] = 1.0f / f.half_extent;
    return f;
  }
  const float half = std::max({-flo.x, -flo.y, fhi.x, fhi.y}) * 1.01f;
  if (!(half < H)) return scene_fit;
  f.half_extent = std::max(half, 1e-4f * H);
  const float n = f.z_near, t = f.half_extent;
  f.projection = glm::frustum(-t * n, t * n, -t * n, t * n, n, f.z_far);
  return f;
}

namespace {

// The smallest step top x 2^(-k/4) (k >= 0) that is at least `half`.
float ladder(float half, float top) {
  if (!(half < top)) return top;
  const float k = std::floor(-4.0f * std::log2(half / top));
  const float step = top * std::exp2(-0.25f * k);
  return step < half ? top * std::exp2(-0.25f * (k - 1.0f)) : step;
}

}  // namespace

ShadowFrustum stabilise(const ShadowFrustum& f, const ShadowFrustum& anchor, int resolution) {
  if (!f.valid || !anchor.valid || f.cube_face >= 0 || f.orthographic != anchor.orthographic) return f;
  ShadowFrustum s = f;
  const float r = float(std::max(resolution, 2));
  if (!f.orthographic) {
    s.half_extent = ladder(f.half_extent, std::max(anchor.half_extent, f.half_extent));
    const float n = s.z_near, t = s.half_extent;
    s.projection = glm::frustum(-t * n, t * n, -t * n, t * n, n, s.z_far);
    return s;
  }
  // f.view = translate(-centre) anchor.view: the centre in the anchor's frame.
  const glm::vec2 centre = -glm::vec2((f.view * glm::inverse(anchor.view))[3]);
  // Snapping moves the centre by at most half a texel, 1 / r of the half-width.
  const float half = ladder(f.half_extent / (1.0f - 1.0f / r), std::max(anchor.half_extent, f.half_extent));
  const float texel = 2.0f * half / r;
  const glm::vec2 snapped = glm::round(centre / texel) * texel;
  s.half_extent = half;
  s.view = glm::translate(glm::mat4(1.0f), glm::vec3(-snapped, 0.0f)) * anchor.view;
  s.projection[0][0] = 1.0f / half;
  s.projection[1][1] = 1.0f / half;
  return s;
}

}  // namespace assm
