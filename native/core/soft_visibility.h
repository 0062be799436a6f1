#pragma once
// CPU reference of the soft-shadow visibility (paper sections 3 and 4) and of
// the two baselines, for one receiver at a time, from a shadow map read back
// from the GPU. The GLSL passes implement the same steps
// (native/shaders/soft_visibility.glsl) and are tested against this.
//
// Conventions: light space has the light centre at the origin, the light in
// the plane z = 0 and the shadow map looking down -Z; a depth z is the
// distance to the light plane. Texel (i, j) has its centre at image
// coordinates (i + 1/2, j + 1/2), row 0 at the bottom, and sees the point
// (x tan z, y tan z, -z) with x, y its NDC coordinates.
#include "core/radial_integration.h"
#include "shaders/gpu_types.h"

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cmath>
#include <limits>
#include <vector>

namespace assm {
namespace detail {

// ShadowMapData's sample_position and image_coordinates for a map of the
// given resolution and frustum (a level of the HSM, whose depths are not
// copied into a ShadowMapData).
inline glm::dvec3 map_sample_position(int resolution, double tan_half, bool orthographic, int i, int j, double z) {
  const double x = (i + 0.5) / resolution * 2.0 - 1.0, y = (j + 0.5) / resolution * 2.0 - 1.0;
  const double s = orthographic ? 1.0 : z;
  return {x * tan_half * s, y * tan_half * s, -z};
}
inline glm::dvec2 map_image_coordinates(int resolution, double tan_half, bool orthographic, const glm::dvec3& p) {
  const double z = orthographic ? 1.0 : -p.z;
  return {(p.x / (tan_half * z) + 1.0) * 0.5 * resolution, (p.y / (tan_half * z) + 1.0) * 0.5 * resolution};
}

}  // namespace detail

struct ShadowMapData {
  int resolution = 0;
  float tan_half = 1.0f;     // perspective frustum: tan of its half angle; orthographic: half width
  bool orthographic = false; // a sun's map
  std::vector<float> depth;  // resolution^2, +inf where nothing was seen
  float at(int i, int j) const {  // +inf outside the map (inline: the visibility loops' read)
    if (unsigned(i) >= unsigned(resolution) || unsigned(j) >= unsigned(resolution))
      return std::numeric_limits<float>::infinity();
    return depth[size_t(j) * size_t(resolution) + size_t(i)];
  }
  glm::dvec3 sample_position(int i, int j, double z) const {  // light space
    return detail::map_sample_position(resolution, tan_half, orthographic, i, j, z);
  }
  glm::dvec2 image_coordinates(const glm::dvec3& p) const {  // texel units
    return detail::map_image_coordinates(resolution, tan_half, orthographic, p);
  }
};

// The min/max hierarchical shadow map (section 3): level 0 is the map, each
// level holds the min and max of the (up to) 2x2 texels below it.
struct Hsm {
  std::vector<int> size;  // texels per side of each level
  std::vector<std::vector<glm::vec2>> level;  // (min, max); level 0 empty where map_depth holds it
  // Level 0 read from the map's own depths (its min and max are the
  // depth), not copied: the CPU backend's, set with each build. Null: level[0].
  const float* map_depth = nullptr;
  glm::vec2 texel(int l, size_t k) const {  // texel k of level l, row-major
    return l == 0 && map_depth ? glm::vec2(map_depth[k]) : level[size_t(l)][k];
  }
  glm::vec2 at(int l, int i, int j) const {  // (+inf, +inf) outside
    const int n = size[size_t(l)];
    if (unsigned(i) >= unsigned(n) || unsigned(j) >= unsigned(n)) return glm::vec2(std::numeric_limits<float>::infinity());
    return texel(l, size_t(j) * size_t(n) + size_t(i));
  }
  int top() const { return int(size.size()) - 1; }
};
Hsm build_hsm(const ShadowMapData& sm);
// build_hsm in steps, for callers that spread the rows over threads: the
// levels allocated with level 0 filled, then rows [j0, j1) of level l >= 1
// from level l - 1.
Hsm allocate_hsm(const ShadowMapData& sm);
void reduce_hsm_rows(Hsm& hsm, int level, int j0, int j1);

// Equation (1): kernel width in texels for a light of width w_l. For a
// directional light (orthographic map, w_l = 2 tan of half the angular
// size, tan_half the half width) it is w_l (z_p - z_min) r / (2 tan_half).
double kernel_width(double light_width, double z_min, double z_p, int resolution, double tan_half,
                    bool orthographic = false);

struct LightShape {
  std::vector<glm::dvec2> polygon;  // light plane, counter-clockwise, contains the origin
  glm::dvec2 half_extent{0.5};      // half widths along x and y (for eq. (1))
  int plane = ASSM_PLANE_AREA;      // which plane (gpu_types.h): see Receiver::set_light_plane
  glm::dvec2 round_axes{0.0};       // round lights: the ellipse's semi-axes (exact); 0: the polygon
  bool round() const { return round_axes.x > 0.0; }
};

// Whether the whole light is above the plane through q with normal n, both
// in the light plane's frame (Receiver::to_plane): a receiver's horizon or
// its facet's plane.
inline bool light_above(const LightShape& light, const glm::dvec3& q, const glm::dvec3& n) {
  if (light.round()) return -std::hypot(n.x * light.round_axes.x, n.y * light.round_axes.y) - glm::dot(n, q) > 0.0;
  for (const glm::dvec2& v : light.polygon)
    if (!(n.x * v.x + n.y * v.y - glm::dot(n, q) > 0.0)) return false;
  return true;
}

struct Receiver {
  glm::dvec3 p;       // light space
  glm::dvec3 n;       // unit normal, light space
  double bias = 0.0;  // metres
  // The back-projection plane as a frame where it is z = 0 with the light
  // centre at the origin: x_plane = plane_rot (x - plane_origin). Identity
  // for area lights (the light's own plane, section 3).
  glm::dmat3 plane_rot{1.0};
  glm::dvec3 plane_origin{0.0};
  double kernel_scale = 1.0;  // a tilted plane's image grows by 1 / cos(tilt)
  // The unit normal of the facet p lies on (light space) where it differs
  // from the shading normal n (smooth shading), else 0. Light below the
  // facet's plane reaches the facet's back, not p: it is not counted
  // visible (make_measure), while n still weighs what is (Lambert's cosine),
  // and samples below the facet's plane do not occlude (occluded_by). Set
  // for the irradiance measure only (light_space_receiver), the one that
  // clips the light to that plane.
  glm::dvec3 facet{0.0};
  bool has_facet() const { return facet != glm::dvec3(0.0); }
  // ASSM_PLANE_SPHERE: the disk through the centre facing p (point and spot
  // lights, as Cycles samples spheres); ASSM_PLANE_SUN: directions, the
  // plane at unit distance from p towards the sun. Call after setting p.
  void set_light_plane(int plane);
  glm::dvec3 to_plane(const glm::dvec3& x) const { return plane_rot * (x - plane_origin); }
  // A sample occludes p when it is closer to the light than p and above p's
  // tangent plane: points below it cannot block any part of the light that p
  // sees, which removes self-shadowing of planar and convex receivers. Where
  // p has a facet, the sample must be above the facet's plane too: a ray
  // from p through a point below that plane reaches the light below it,
  // which the measure leaves out already (make_measure). Testing the
  // smooth normal's plane alone counted the mesh's own next facet, beside
  // p and above that plane, as an occluder a texel away, whose contour the
  // back-projection magnifies (REFERENCE tests both planes too).
  bool occluded_by(const ShadowMapData& sm, int i, int j) const;
  // The two planes' test of a sample at s - p = d (occluded_by's, without
  // the depth test).
  bool above_planes(const glm::dvec3& d) const {
    return glm::dot(n, d) > bias && (!has_facet() || glm::dot(facet, d) > bias);
  }
};

// Depth bias of the soft methods, in metres: `scale` shadow-map texels at the
// receiver's depth (the tangent-plane test of Receiver::occluded_by does the
// rest). The GLSL passes compute the same.
inline double soft_shadow_bias(double scale, double tan_half, int resolution, double z_p) {
  return scale * 2.0 * tan_half * z_p / resolution;
}

enum class PixelClass { Lit = 0, Umbra = 1, Penumbra = 2 };

struct SsmResult {
  double visibility = 1.0;
  PixelClass cls = PixelClass::Lit;
  glm::dvec2 kernel_half{0.0};  // texels
  int level = 0;                // HSM level of the last refinement
  int edges = 0;                // contour edges integrated
};

// The kernel of eq. (1) refined iteratively with the local minimum depth of
// HSM level floor(log2(w_k)) (section 3), and the classification from the
// kernel's depth bounds.
// `z_start`: a depth from which to start the refinement instead of the
// map's minimum, from KernelGroup::start for a group holding r.
SsmResult classify(const ShadowMapData& sm, const Hsm& hsm, const LightShape& light, const Receiver& r,
                   double z_start = -std::numeric_limits<double>::infinity());

// classify()'s refinement once for a group of receivers (neighbouring
// pixels), with the box that holds all of their kernels. The refinement is
// monotone: a larger z_min gives a smaller kernel and no lower minimum. The
// group's box holds each receiver's kernel for any z_min, so its z_min stays
// at or below each receiver's own at every step, and a receiver's
// refinement started there ends where it ends from the map's minimum (as
// long as neither reaches ASSM_KERNEL_REFINEMENTS steps), in fewer steps.
class KernelGroup {
 public:
  KernelGroup(const ShadowMapData& sm, const LightShape& light) : sm_(sm), light_(light) {}
  void add(const Receiver& r);
  // classify()'s z_start for every receiver added.
  double start(const Hsm& hsm) const;

 private:
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  const ShadowMapData& sm_;
  const LightShape& light_;
  glm::dvec3 lo_{kInf}, hi_{-kInf};  // the box of the receivers in light space
  double half_scale_ = 0.0;          // the largest of KernelSizer's
};

// The visibility of r where no sample occludes it: the share of the light's
// irradiance above r's facet plane (Receiver::facet), 1 where the light is
// wholly above it, without a facet, or for the area measure.
double facet_visibility(const LightShape& light, const Receiver& r, Integral integral);

// Section 4: contour edges of the blocks in the kernel, back-projected and
// radially integrated, started from the centre's inside/outside test.
SsmResult ssm_visibility(const ShadowMapData& sm, const Hsm& hsm, const LightShape& light,
                         const Receiver& r, float t, Integral integral);

// The contour and radial integration of section 4 on any map (a level of
// the HSM included), for the kernel half size `kernel_half` in that map's
// texels; the classification is the caller's. The walk tests the kernel's
// samples a row at a time and visits only the blocks whose samples disagree.
// With `hsm` (whose level `level` holds the map's texels), it skips bands of
// 8 block rows that the HSM's bounds show have no contour edge, as the GLSL
// skips 8x8 tiles (tile_is_empty/_full); the result is the same.
double contour_visibility(const ShadowMapData& map, const LightShape& light, const Receiver& r,
                          const glm::dvec2& kernel_half, float t, Integral integral, int* edges = nullptr,
                          const Hsm* hsm = nullptr, int level = 0);

// The HSM's levels as maps of their minimum depth (section 5.1: coarse
// levels use the min depth), level 0 being the shadow map itself.
std::vector<ShadowMapData> hsm_level_maps(const ShadowMapData& sm, const Hsm& hsm);

struct AdaptiveParams {
  double tk = 32.0;     // kernel threshold in texels (eq. 2)
  double beta = 0.05;   // width of the level blending region (section 5.1)
  float t = 0.0f;       // contour t at the finest level; coarse levels use t = 1
  Integral integral = Integral::Weighted;
};

struct AdaptiveResult {
  double visibility = 1.0;
  PixelClass cls = PixelClass::Lit;
  double lambda = 0.0;    // eq. (3), the continuous level
  double kernel = 0.0;    // conservative kernel width, level-0 texels
  double z_occ = 0.0;     // the smooth occluder depth (0: no occluder texel near p')
};

// Section 5.1's z_occ: bilinear filtering of the occluder depths of the HSM
// level that the conservative kernel width `kernel` (level-0 texels)
// selects by eq. (2) with threshold tk (z 0 when no occluder texel is near
// p'), and `coverage`, the bilinear weight of the texels that occlude p:
// 0 where none does, 1 where all four do, continuous in p between.
struct OccluderDepth {
  double z = 0.0;
  double coverage = 0.0;
};
OccluderDepth occluder_depth(const ShadowMapData& sm, const Hsm& hsm, const Receiver& r, double kernel, double tk);

// Section 5.1: the receiver's continuous level lambda = log2(w~k / tk) from
// the smooth occluder depth z_occ (bilinear filtering of the occluder depths
// of the HSM level that the conservative kernel selects), the visibility at
// level floor(lambda) and, within beta of a level change, blended with the
// next level as in the paper's pseudo-code.
AdaptiveResult adaptive_visibility(const std::vector<ShadowMapData>& levels, const Hsm& hsm,
                                   const LightShape& light, const Receiver& r, const AdaptiveParams& params);
// Its two steps, for a receiver classified as `k` by classify(): lambda and
// z_occ (visibility left at the classification's), then the visibility at
// floor(lambda) blended with the next level within beta.
AdaptiveResult adaptive_level(const ShadowMapData& sm, const Hsm& hsm, const LightShape& light, const Receiver& r,
                              const SsmResult& k, double tk);
double adaptive_blend(const std::vector<ShadowMapData>& levels, const Hsm& hsm, const LightShape& light,
                      const Receiver& r, const SsmResult& k, double lambda, const AdaptiveParams& params);

// The receiver as seen by HSM level `level`: the depth bias grows with the
// level's texel size (its samples are the min over 2^level texels).
Receiver receiver_at_level(const Receiver& r, int level);
double level_bias(double bias, int level);  // its bias

// [GBP06]: every occluding sample of the kernel back-projected as a
// quadrilateral parallel to the light, extended to its occluding neighbours
// to fill gaps, areas summed (overlaps count twice: overestimation).
double gbp06_visibility(const ShadowMapData& sm, const Hsm& hsm, const LightShape& light,
                        const Receiver& r, Integral integral);
// The same for a receiver classified as `k` by classify().
double gbp06_visibility(const ShadowMapData& sm, const LightShape& light, const Receiver& r, Integral integral,
                        const SsmResult& k);

// PCSS (Fernando 2005): blocker search over the eq. (1) kernel of the
// scene's minimum depth, penumbra estimate from the average blocker depth,
// percentage-closer filtering over it.
double pcss_visibility(const ShadowMapData& sm, const Hsm& hsm, const LightShape& light, const Receiver& r);

// Caps that keep the baselines' cost bounded, shared with GLSL.
inline constexpr int kPcssSearchSamples = ASSM_PCSS_SEARCH_SAMPLES;  // per axis
inline constexpr int kPcssFilterSamples = ASSM_PCSS_FILTER_SAMPLES;  // per axis

}  // namespace assm
