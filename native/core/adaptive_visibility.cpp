// Section 5.1 on the CPU: the light-space multi-resolution (z_occ, the
// continuous level lambda of eq. (3) and the blending of two HSM levels).
// The GLSL twin is in native/shaders/soft_visibility.glsl.
#include "core/soft_visibility.h"
#include "core/visibility_terms.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace assm {
using detail::kernel_level;

std::vector<ShadowMapData> hsm_level_maps(const ShadowMapData& sm, const Hsm& hsm) {
  std::vector<ShadowMapData> maps;
  for (int l = 0; l <= hsm.top(); ++l) {
    ShadowMapData m;
    m.resolution = hsm.size[size_t(l)];
    m.tan_half = sm.tan_half;
    m.orthographic = sm.orthographic;
    const size_t texels = size_t(m.resolution) * size_t(m.resolution);
    m.depth.reserve(texels);
    for (size_t k = 0; k < texels; ++k) m.depth.push_back(hsm.texel(l, k).x);
    maps.push_back(std::move(m));
  }
  return maps;
}

double level_bias(double bias, int level) { return level > 0 ? bias * std::ldexp(ASSM_LEVEL_BIAS, level) : bias; }

Receiver receiver_at_level(const Receiver& r, int level) {
  Receiver rl = r;
  rl.bias = level_bias(r.bias, level);
  return rl;
}

OccluderDepth occluder_depth(const ShadowMapData& sm, const Hsm& hsm, const Receiver& r, double kernel, double tk) {
  const double zp = -r.p.z;
  // The level the conservative kernel selects (eq. 2 with the min-depth kernel).
  const int l0 = kernel_level(kernel / tk, hsm.top());  // floor(log2)
  // An occluder texel is one that occludes p at that level (occluded_by with
  // the level's texels and bias, as the contour walk reads it): a coarse
  // min depth also holds p's own surface across 2^l0 texels, nearer to the
  // light than p wherever the surface slopes, and counting it would put
  // z_occ at the receiver (eq. 4's penumbra near 0, lambda too fine).
  const int res = hsm.size[size_t(l0)];
  const Receiver rl = receiver_at_level(r, l0);
  const double bias = rl.bias;
  const glm::dvec2 c = detail::map_image_coordinates(res, sm.tan_half, sm.orthographic, r.p) - 0.5;
  const glm::dvec2 f = c - glm::floor(c);
  const int ci = int(std::floor(c.x)), cj = int(std::floor(c.y));
  double sum = 0.0, weight = 0.0;
  for (int dj = 0; dj < 2; ++dj)
    for (int di = 0; di < 2; ++di) {
      const int i = ci + di, j = cj + dj;
      const float z = hsm.at(l0, i, j).x;
      const double w = (di ? f.x : 1.0 - f.x) * (dj ? f.y : 1.0 - f.y);
      if (!(w > 0.0 && z < zp - bias)) continue;
      const glm::dvec3 sample = detail::map_sample_position(res, sm.tan_half, sm.orthographic, i, j, z);
      if (rl.above_planes(sample - r.p)) {
        sum += w * z;
        weight += w;
      }
    }
  if (!(weight > 0.0)) return {};
  return {sum / weight, std::min(weight, 1.0)};
}

AdaptiveResult adaptive_level(const ShadowMapData& sm, const Hsm& hsm, const LightShape& light, const Receiver& r,
                              const SsmResult& k, double tk) {
  AdaptiveResult out;
  out.cls = k.cls;
  out.visibility = k.visibility;
  out.kernel = 2.0 * std::max(k.kernel_half.x, k.kernel_half.y);
  if (k.cls != PixelClass::Penumbra) return out;
  const double zp = -r.p.z;
  const OccluderDepth occ = occluder_depth(sm, hsm, r, out.kernel, tk);
  out.z_occ = occ.z;
  // w~k of eq. (1) with z_occ, where the texels over p' occlude it, and the
  // conservative width where they do not, weighted by their coverage: the
  // bilinear filtering of section 5.1 with no occluder depth known off the
  // occluder, continuous as p crosses its outline (counting z_occ as soon
  // as one texel occludes steps lambda there, by a level where the kernel's
  // z_min is a nearer occluder). Lambda of eq. (3).
  double w_smooth = out.kernel;
  if (occ.z > 0.0)
    w_smooth = occ.coverage * r.kernel_scale *
                   kernel_width(2.0 * std::max(light.half_extent.x, light.half_extent.y), occ.z, zp,
                                sm.resolution, sm.tan_half, sm.orthographic) +
               (1.0 - occ.coverage) * out.kernel;
  // Held at most ASSM_LEVEL_SLACK levels finer than eq. (2)'s level of the
  // conservative kernel (see continuous_level in soft_visibility.glsl).
  const double lambda = std::max(std::log2(std::max(w_smooth, 1e-9) / tk),
                                 std::log2(std::max(out.kernel, 1e-9) / tk) - ASSM_LEVEL_SLACK);
  out.lambda = std::clamp(lambda, 0.0, double(hsm.top()));
  return out;
}

double adaptive_blend(const std::vector<ShadowMapData>& levels, const Hsm& hsm, const LightShape& light,
                      const Receiver& r, const SsmResult& k, double lambda, const AdaptiveParams& a) {
  const int top = hsm.top();
  const auto vis = [&](int level) {
    const Receiver rl = receiver_at_level(r, level);
    return contour_visibility(levels[size_t(level)], light, rl, k.kernel_half / std::ldexp(1.0, level),
                              level > 0 ? 1.0f : a.t, a.integral, nullptr, &hsm, level);
  };
  // The paper's pseudo-code; its second weight reads (d / beta) / 2, which
  // exceeds 1 for d near 1: (1 - (1 - d) / beta) / 2 is the one that meets
  // the next level's (1 - d' / beta) / 2 at 1/2, so the result is continuous.
  const int lod = std::min(int(std::floor(lambda)), top);
  const double d = lambda - lod;
  double v = vis(lod);
  if (d < a.beta && lod > 0) {
    const double w = (1.0 - d / a.beta) / 2.0;
    v = (1.0 - w) * v + w * vis(lod - 1);
  } else if (1.0 - d < a.beta && lod < top) {
    const double w = (1.0 - (1.0 - d) / a.beta) / 2.0;
    v = (1.0 - w) * v + w * vis(lod + 1);
  }
  return v;
}

AdaptiveResult adaptive_visibility(const std::vector<ShadowMapData>& levels, const Hsm& hsm,
                                   const LightShape& light, const Receiver& r, const AdaptiveParams& a) {
  const SsmResult k = classify(levels[0], hsm, light, r);
  AdaptiveResult out = adaptive_level(levels[0], hsm, light, r, k, a.tk);
  if (k.cls == PixelClass::Lit) out.visibility = facet_visibility(light, r, a.integral);
  if (k.cls == PixelClass::Penumbra) out.visibility = adaptive_blend(levels, hsm, light, r, k, out.lambda, a);
  return out;
}

}  // namespace assm
