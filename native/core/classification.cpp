// Section 3: eq. (1)'s kernel refined with the HSM, and the classification
// of a receiver as lit, umbra or penumbra from the kernel's depth bounds.
#include "core/occlusion_test.h"
#include "core/soft_visibility.h"
#include "core/visibility_terms.h"

#include <algorithm>

namespace assm {
using namespace detail;
namespace {

// Min and max depth over the texels of HSM level l covering the box [lo,
// hi] (texels of level 0). Texels outside the map are (+inf, +inf): only
// the range inside is read, so a kernel far wider than the map (an occluder
// almost at the light, eq. 1's 1 / z_min) costs no more than the whole
// level. A box holding another gives bounds no tighter at any level at or
// above the other's: the scale is a power of two, floor is monotone and
// each texel holds its 2x2 texels below.
inline glm::vec2 level_bounds(const Hsm& hsm, int l, glm::dvec2 lo, glm::dvec2 hi) {
  const double s = inverse_power_of_two(l);
  const int n = hsm.size[size_t(l)];
  const auto texel = [n](double x) { return floor_clamped(x, -1, n); };  // -1 and n: outside
  const int i0 = texel(lo.x * s), i1 = texel(hi.x * s);
  const int j0 = texel(lo.y * s), j1 = texel(hi.y * s);
  glm::vec2 b(kInf, -kInf);
  if (i0 < 0 || j0 < 0 || i1 >= n || j1 >= n) b.y = kInf;  // the box reaches outside
  for (int j = std::max(j0, 0); j <= std::min(j1, n - 1); ++j)
    for (int i = std::max(i0, 0); i <= std::min(i1, n - 1); ++i) {
      const glm::vec2 v = hsm.texel(l, size_t(j) * size_t(n) + size_t(i));
      b = {std::min(b.x, v.x), std::max(b.y, v.y)};
    }
  return b;
}

}  // namespace

SsmResult classify(const ShadowMapData& sm, const Hsm& hsm, const LightShape& light, const Receiver& r,
                   double z_start) {
  SsmResult res;
  const double zp = -r.p.z;
  double z_min = std::max(double(hsm.at(hsm.top(), 0, 0).x), z_start);
  if (!(z_min < zp - r.bias)) return res;  // nothing closer to the light: lit
  const KernelSizer kernel(sm, light, r);
  glm::vec2 bounds(float(z_min), kInf);
  for (int it = 0; it < ASSM_KERNEL_REFINEMENTS; ++it) {
    const KernelBox k = kernel.box(z_min);
    res.kernel_half = k.half;
    res.level = kernel_level(2.0 * std::max(k.half.x, k.half.y), hsm.top());  // floor(log2(w))
    bounds = level_bounds(hsm, res.level, k.centre - k.half, k.centre + k.half);
    if (!(bounds.x < zp - r.bias)) return res;  // lit
    if (!(bounds.x > z_min)) break;             // converged
    z_min = bounds.x;
  }
  res.kernel_half = kernel.half(z_min);
  // Lit too where no sample of the kernel closer than p can lie above p's
  // tangent plane (or its facet's): the walk would find no occluder. The
  // box of the kernel's texels and depths is wide, so this holds mostly
  // where the light lies below p's planes (receivers facing away from it,
  // past the terminator), whose kernels the HSM's depths alone fill with
  // occluder candidates.
  // (The samples that the walk reads for that kernel, their depths within
  // the kernel's bounds: uniform_samples' tests, over the kernel.)
  const auto [lo, hi] = kernel_samples(sm.resolution, kernel.centre(), res.kernel_half);
  const OcclusionTest samples(sm, r);
  if (samples.box_below(lo, hi, bounds.x, std::min(double(bounds.y), zp - r.bias))) return res;
  // Umbra needs every sample to occlude, so that the walk would give 0 too.
  // The HSM bounds only see depths, so the kernel's samples must also pass
  // the tangent-plane test: on a receiver sloped away from the light the
  // samples of its own surface are closer than p. Testing only those around
  // p' called umbra a receiver beside an occluder's contact line, whose
  // kernel also holds its own surface towards the light, and the
  // visibility there dropped to 0 from 0.1 as p moved by a texel.
  if (bounds.y < zp - r.bias && samples.box_above(lo, hi, bounds.x, bounds.y)) {
    res.cls = PixelClass::Umbra;
    res.visibility = 0.0;
  } else {
    res.cls = PixelClass::Penumbra;
  }
  return res;
}

void KernelGroup::add(const Receiver& r) {
  lo_ = glm::min(lo_, r.p);
  hi_ = glm::max(hi_, r.p);
  half_scale_ = std::max(half_scale_, 0.5 * r.kernel_scale);
}

double KernelGroup::start(const Hsm& hsm) const {
  double z_min = hsm.at(hsm.top(), 0, 0).x;
  const double zp = -lo_.z;  // the farthest receiver
  if (!(zp > 0.0)) return z_min;  // none, or one behind the light
  // The box of the kernels' centres p' (KernelSizer's): p.x / z_p and
  // p.y / z_p are monotone in p.x, p.y and z_p, and so is their rounding, so
  // their extremes lie at the box's corners.
  const double near = -hi_.z;
  const glm::dvec3 far_hi(hi_.x, hi_.y, -zp), near_lo(lo_.x, lo_.y, -near);
  const glm::dvec2 lo = glm::min(sm_.image_coordinates(near_lo), sm_.image_coordinates(lo_));
  const glm::dvec2 hi = glm::max(sm_.image_coordinates(hi_), sm_.image_coordinates(far_hi));
  const KernelSizer sizer(sm_, light_);
  const KernelSizer::Terms widest{glm::dvec2(0.0), zp, 1.0 / zp, half_scale_};
  // Past the farthest receiver every one is lit (and the kernel would turn
  // inside out).
  for (int it = 0; it < ASSM_KERNEL_REFINEMENTS && z_min < zp; ++it) {
    const glm::dvec2 h = sizer.half(z_min, widest);
    // The level of the box's width, as a receiver's is its kernel's: at
    // least each receiver's own, and 2 or 3 texels across.
    const glm::dvec2 box_lo = lo - h, box_hi = hi + h, width = box_hi - box_lo;
    const int level = kernel_level(std::max(width.x, width.y), hsm.top());
    const glm::vec2 bounds = level_bounds(hsm, level, box_lo, box_hi);
    if (!(bounds.x > z_min)) break;
    z_min = bounds.x;
  }
  return z_min;
}

}  // namespace assm
