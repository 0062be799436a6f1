#include "core/soft_visibility.h"

#include "core/contour.h"
#include "core/visibility_terms.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>

namespace assm {
using namespace detail;
namespace {

// Min and max depth over the texels of HSM level l covering the box.
glm::vec2 level_bounds(const Hsm& hsm, int l, const KernelBox& k) {
  const double s = std::ldexp(1.0, l);
  const int i0 = int(std::floor((k.centre.x - k.half.x) / s)), i1 = int(std::floor((k.centre.x + k.half.x) / s));
  const int j0 = int(std::floor((k.centre.y - k.half.y) / s)), j1 = int(std::floor((k.centre.y + k.half.y) / s));
  glm::vec2 b(kInf, -kInf);
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      const glm::vec2 v = hsm.at(l, i, j);
      b = {std::min(b.x, v.x), std::max(b.y, v.y)};
    }
  return b;
}

// Receiver::occluded_by for one receiver and map with the receiver's terms
// hoisted out of the kernel walk (the CPU backend's hot loop): the sample of
// depth z at texel (i, j), s = (x tan z', y tan z', -z) with z' = z (1 for
// an orthographic map), occludes p when z < z_p - bias and n.(s - p) > bias,
// that is (n_x tan x + n_y tan y) z' - n_z z > bias + n.p.
class OcclusionTest {
 public:
  OcclusionTest(const ShadowMapData& sm, const Receiver& r)
      : depth_(sm.depth.data()), res_(sm.resolution), ortho_(sm.orthographic), z_limit_(-r.p.z - r.bias),
        kx_(r.n.x * sm.tan_half), ky_(r.n.y * sm.tan_half), nz_(r.n.z), plane_(r.bias + glm::dot(r.n, r.p)),
        texel_(2.0 / sm.resolution) {}
  bool operator()(int i, int j) const {
    if (unsigned(i) >= unsigned(res_) || unsigned(j) >= unsigned(res_)) return false;  // +inf outside
    const double z = depth_[size_t(j) * size_t(res_) + size_t(i)];
    if (!(z < z_limit_)) return false;
    return above(i, j, z);
  }
  // Whether the sample of texel (i, j) at depth z is above p's tangent plane.
  bool above(int i, int j, double z) const {
    const double x = (i + 0.5) * texel_ - 1.0, y = (j + 0.5) * texel_ - 1.0;  // NDC of the texel centre
    return (kx_ * x + ky_ * y) * (ortho_ ? 1.0 : z) - nz_ * z > plane_;
  }
  double z_limit() const { return z_limit_; }

 private:
  const float* depth_;
  int res_;
  bool ortho_;
  double z_limit_, kx_, ky_, nz_, plane_, texel_;
};

unsigned block_mask(const ShadowMapData& sm, const Receiver& r, int i, int j) {
  return unsigned(r.occluded_by(sm, i, j)) | unsigned(r.occluded_by(sm, i + 1, j)) << 1 |
         unsigned(r.occluded_by(sm, i + 1, j + 1)) << 2 | unsigned(r.occluded_by(sm, i, j + 1)) << 3;
}

// Texel of sample k of the block whose lower-left sample is (i, j).
glm::ivec2 block_texel(int i, int j, int k) { return {i + ((k == 1 || k == 2) ? 1 : 0), j + (k >= 2 ? 1 : 0)}; }

}  // namespace

float ShadowMapData::at(int i, int j) const {
  if (i < 0 || j < 0 || i >= resolution || j >= resolution) return kInf;
  return depth[size_t(j) * size_t(resolution) + size_t(i)];
}

glm::dvec3 ShadowMapData::sample_position(int i, int j, double z) const {
  const double x = (i + 0.5) / resolution * 2.0 - 1.0, y = (j + 0.5) / resolution * 2.0 - 1.0;
  const double s = orthographic ? 1.0 : z;
  return {x * tan_half * s, y * tan_half * s, -z};
}

glm::dvec2 ShadowMapData::image_coordinates(const glm::dvec3& p) const {
  const double z = orthographic ? 1.0 : -p.z;
  return {(p.x / (tan_half * z) + 1.0) * 0.5 * resolution, (p.y / (tan_half * z) + 1.0) * 0.5 * resolution};
}

glm::vec2 Hsm::at(int l, int i, int j) const {
  const int n = size[size_t(l)];
  if (i < 0 || j < 0 || i >= n || j >= n) return {kInf, kInf};
  return level[size_t(l)][size_t(j) * size_t(n) + size_t(i)];
}

Hsm allocate_hsm(const ShadowMapData& sm) {
  Hsm h;
  h.size.push_back(sm.resolution);
  h.level.emplace_back(sm.depth.size());
  for (size_t k = 0; k < sm.depth.size(); ++k) h.level[0][k] = {sm.depth[k], sm.depth[k]};
  while (h.size.back() > 1) {
    const int n = (h.size.back() + 1) / 2;
    h.size.push_back(n);
    h.level.emplace_back(size_t(n) * size_t(n));
  }
  return h;
}

void reduce_hsm_rows(Hsm& h, int l, int j0, int j1) {
  const int n = h.size[size_t(l)], below = h.size[size_t(l) - 1];
  const std::vector<glm::vec2>& src = h.level[size_t(l) - 1];
  std::vector<glm::vec2>& dst = h.level[size_t(l)];
  for (int j = j0; j < j1; ++j)
    for (int i = 0; i < n; ++i) {
      glm::vec2 b(kInf, -kInf);
      for (int dj = 0; dj < 2; ++dj)
        for (int di = 0; di < 2; ++di) {
          const int x = 2 * i + di, y = 2 * j + dj;
          if (x >= below || y >= below) continue;
          const glm::vec2 v = src[size_t(y) * size_t(below) + size_t(x)];
          b = {std::min(b.x, v.x), std::max(b.y, v.y)};
        }
      dst[size_t(j) * size_t(n) + size_t(i)] = b;
    }
}

Hsm build_hsm(const ShadowMapData& sm) {
  Hsm h = allocate_hsm(sm);
  for (int l = 1; l <= h.top(); ++l) reduce_hsm_rows(h, l, 0, h.size[size_t(l)]);
  return h;
}

double kernel_width(double light_width, double z_min, double z_p, int resolution, double tan_half,
                    bool orthographic) {
  // w_k = w_l z_n r / w_n (1/z_min - 1/z_p), with w_n = 2 z_n tan.
  if (orthographic) return light_width * resolution / (2.0 * tan_half) * (z_p - z_min);
  return light_width * resolution / (2.0 * tan_half) * (1.0 / z_min - 1.0 / z_p);
}

void Receiver::set_light_plane(int plane) {
  plane_rot = glm::dmat3(1.0);
  plane_origin = glm::dvec3(0.0);
  kernel_scale = 1.0;
  if (plane == ASSM_PLANE_SPHERE) {
    const glm::dvec3 d = -glm::normalize(p);
    const glm::dvec3 e1 = glm::normalize(glm::cross(glm::dvec3(0, 1, 0), d)), e2 = glm::cross(d, e1);
    plane_rot = glm::transpose(glm::dmat3(e1, e2, d));
    kernel_scale = 1.0 / std::max(d.z, 0.2);
  } else if (plane == ASSM_PLANE_SUN) {
    plane_origin = p + glm::dvec3(0, 0, 1);
  }
}

bool Receiver::occluded_by(const ShadowMapData& sm, int i, int j) const {
  const float z = sm.at(i, j);
  if (!(z < -p.z - bias)) return false;
  return glm::dot(n, sm.sample_position(i, j, z) - p) > bias;
}

SsmResult classify(const ShadowMapData& sm, const Hsm& hsm, const LightShape& light, const Receiver& r) {
  SsmResult res;
  const double zp = -r.p.z;
  double z_min = hsm.at(hsm.top(), 0, 0).x;
  if (!(z_min < zp - r.bias)) return res;  // nothing closer to the light: lit
  glm::vec2 bounds(float(z_min), kInf);
  for (int it = 0; it < 16; ++it) {
    const KernelBox k = kernel_box(sm, light, r, z_min);
    res.kernel_half = k.half;
    const double w = 2.0 * std::max(k.half.x, k.half.y);
    res.level = std::clamp(int(std::floor(std::log2(std::max(w, 1.0)))), 0, hsm.top());
    bounds = level_bounds(hsm, res.level, k);
    if (!(bounds.x < zp - r.bias)) return res;  // lit
    if (!(bounds.x > z_min)) break;             // converged
    z_min = bounds.x;
  }
  res.kernel_half = kernel_box(sm, light, r, z_min).half;
  // Umbra needs every sample to occlude. The HSM bounds only see depths, so
  // the four samples around p' must also pass the tangent-plane test: on a
  // receiver sloped away from the light its own samples are closer than p.
  const glm::dvec2 c = sm.image_coordinates(r.p);
  const int i0 = int(std::floor(c.x - 0.5)), j0 = int(std::floor(c.y - 0.5));
  if (bounds.y < zp - r.bias && block_mask(sm, r, i0, j0) == 15u) {
    res.cls = PixelClass::Umbra;
    res.visibility = 0.0;
  } else {
    res.cls = PixelClass::Penumbra;
  }
  return res;
}

SsmResult ssm_visibility(const ShadowMapData& sm, const Hsm& hsm, const LightShape& light,
                         const Receiver& r, float t, Integral integral) {
  SsmResult res = classify(sm, hsm, light, r);
  if (res.cls != PixelClass::Penumbra) return res;
  const HsmTiles tiles{&hsm, &sm, 0};
  res.visibility = contour_visibility(sm, light, r, res.kernel_half, t, integral, &res.edges, &tiles);
  return res;
}

namespace {

// True when every block of the size x size tile (a power of two) whose
// lower-left block is t0 has mask 0, or every one mask 15: HSM level
// `level` + log2(size) holds the tile's size + 1 samples per side in 2x2
// texels (more where the HSM's top clamps it: still a bound).
bool uniform_tile(const HsmTiles& tiles, const OcclusionTest& occludes, glm::ivec2 t0, int size) {
  const Hsm& hsm = *tiles.hsm;
  const int top = hsm.top(), l = std::min(tiles.level + std::countr_zero(unsigned(size)), top);
  const int d = l - tiles.level, n = hsm.size[size_t(l)];
  const glm::ivec2 lo = glm::max(t0 >> d, glm::ivec2(0)), hi = glm::min((t0 + size) >> d, glm::ivec2(n - 1));
  const std::vector<glm::vec2>& level = hsm.level[size_t(l)];
  float lo_z = kInf, hi_z = -kInf;
  // Texels outside the map are +inf: never occluding.
  if ((t0 >> d) != lo || ((t0 + size) >> d) != hi) hi_z = kInf;
  for (int j = lo.y; j <= hi.y; ++j)
    for (int i = lo.x; i <= hi.x; ++i) {
      const glm::vec2 v = level[size_t(j) * size_t(n) + size_t(i)];
      lo_z = std::min(lo_z, v.x);
      hi_z = std::max(hi_z, v.y);
    }
  if (!(lo_z < occludes.z_limit())) return true;   // no sample occludes: every mask 0
  if (!(hi_z < occludes.z_limit())) return false;  // some sample is not closer
  // Every sample above p's tangent plane too (every mask 15): n.(s - p) is
  // multilinear in x, y and depth, so the box's 8 corners bound it.
  for (int k = 0; k < 8; ++k)
    if (!occludes.above(t0.x + (k & 1) * size, t0.y + ((k >> 1) & 1) * size, (k & 4) ? hi_z : lo_z)) return false;
  return true;
}

}  // namespace

double contour_visibility(const ShadowMapData& sm, const LightShape& light, const Receiver& r,
                          const glm::dvec2& kernel_half, float t, Integral integral, int* edge_count,
                          const HsmTiles* tiles) {
  const LightPlaneMeasure measure = make_measure(r, integral);
  const double full = light_measure(light, measure);
  if (!(std::abs(full) > 1e-12)) return 1.0;  // the light is below the horizon: nothing to shadow
  const glm::dvec2 c = sm.image_coordinates(r.p);
  // Figure 5b: is the light centre visible? The contour of the block around
  // p's projection p' tells, not a plain depth test.
  const int i0 = int(std::floor(c.x - 0.5)), j0 = int(std::floor(c.y - 0.5));
  const glm::dvec2 q = 2.0 * (c - glm::dvec2(i0 + 1, j0 + 1));
  const bool centre_occluded = inside_contour(block_mask(sm, r, i0, j0), t, glm::vec2(q));
  double visible = centre_occluded ? 0.0 : full;

  const glm::dvec2 h = kernel_half;
  const int bi0 = int(std::ceil(c.x - h.x - 1.5)), bi1 = int(std::floor(c.x + h.x - 0.5));
  const int bj0 = int(std::ceil(c.y - h.y - 1.5)), bj1 = int(std::floor(c.y + h.y - 0.5));
  std::array<ContourEdge, 2> edges;
  int count = 0;
  const auto lift = [&](int i, int j, const glm::vec2& local, int holder) {
    const glm::ivec2 tx = block_texel(i, j, holder);
    const double z = sm.at(tx.x, tx.y);
    // The end point's image position in texels, at its holder's depth.
    const double u = i + 1 + 0.5 * local.x, v = j + 1 + 0.5 * local.y;
    const double x = u / sm.resolution * 2.0 - 1.0, y = v / sm.resolution * 2.0 - 1.0;
    const double s = sm.orthographic ? 1.0 : z;
    return back_project(r, {x * sm.tan_half * s, y * sm.tan_half * s, -z});
  };
  // The kernel's blocks as a quadtree of tiles from 8x8 blocks down: a tile
  // whose samples all pass or all fail the occlusion test has no contour
  // edge (HsmTiles::uniform, the GLSL's tile_is_empty/_full at 8x8).
  const OcclusionTest occludes(sm, r);
  // The block whose lower-left sample is (i, j), `left` its samples (i, j)
  // and (i, j + 1) as mask bits 0 and 3; returns its right column's bits
  // as the next block's left ones.
  const auto block = [&](int i, int j, unsigned left) {
    const unsigned mask = left | unsigned(occludes(i + 1, j)) << 1 | unsigned(occludes(i + 1, j + 1)) << 2;
    const unsigned right = (mask >> 1 & 1u) | (mask >> 2 & 1u) << 3;
    if (mask == 0u || mask == 15u) return right;
    const int n = contour_edges(mask, t, edges);
    for (int e = 0; e < n; ++e) {
      const ContourEdge& ce = edges[size_t(e)];
      visible += edge_measure(lift(i, j, ce.a, ce.holder_a), lift(i, j, ce.b, ce.holder_b), light, measure);
      ++count;
    }
    return right;
  };
  const auto tile = [&](auto&& self, glm::ivec2 t0, int size) -> void {
    if (t0.x > bi1 || t0.y > bj1 || t0.x + size <= bi0 || t0.y + size <= bj0) return;  // outside the kernel
    if (tiles && uniform_tile(*tiles, occludes, t0, size)) return;
    if (size > 4) {
      for (int k = 0; k < 4; ++k) self(self, t0 + glm::ivec2((k & 1) * size / 2, (k >> 1) * size / 2), size / 2);
      return;
    }
    const int first = std::max(t0.x, bi0), last = std::min(t0.x + size - 1, bi1);
    for (int j = std::max(t0.y, bj0); j <= std::min(t0.y + size - 1, bj1); ++j) {
      unsigned left = unsigned(occludes(first, j)) | unsigned(occludes(first, j + 1)) << 3;
      for (int i = first; i <= last; ++i) left = block(i, j, left);
    }
  };
  for (int tj = bj0 & ~7; tj <= bj1; tj += 8)
    for (int ti = bi0 & ~7; ti <= bi1; ti += 8) tile(tile, {ti, tj}, 8);
  if (edge_count) *edge_count = count;
  // The centre test works in the image, the integration on the light plane;
  // where an edge near p' joins samples of different depths they can
  // disagree, and the sum then lands a whole light outside [0, 1]. The
  // edges add -occluded when the centre is visible and +visible when it is
  // not, so there the other start is the consistent one (as in GLSL).
  double v = visible / full;
  constexpr double kSlack = 0.05;
  if (!centre_occluded && v > 1.0 + kSlack) v -= 1.0;
  if (centre_occluded && v < -kSlack) v += 1.0;
  return std::clamp(v, 0.0, 1.0);
}

}  // namespace assm
