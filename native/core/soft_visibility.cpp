#include "core/soft_visibility.h"

#include "core/chain_integral.h"
#include "core/contour.h"
#include "core/light_wedges.h"
#include "core/occlusion_test.h"
#include "core/visibility_terms.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <bit>
#include <utility>
#include <cmath>
#include <cstdint>
#include <limits>

namespace assm {
using namespace detail;
namespace {

unsigned block_mask(const ShadowMapData& sm, const Receiver& r, int i, int j) {
  return unsigned(r.occluded_by(sm, i, j)) | unsigned(r.occluded_by(sm, i + 1, j)) << 1 |
         unsigned(r.occluded_by(sm, i + 1, j + 1)) << 2 | unsigned(r.occluded_by(sm, i, j + 1)) << 3;
}

// The depth bounds of HSM level level + 3 (8x8 texels each) over the
// samples [lo, hi] (inclusive, texels of HSM level `level`).
struct BandDepths {
  float lo_z = kInf, hi_z = -kInf;
};
BandDepths band_depths(const Hsm& hsm, int level, glm::ivec2 lo, glm::ivec2 hi) {
  const int l = std::min(level + 3, hsm.top()), d = l - level, n = hsm.size[size_t(l)];
  const glm::ivec2 a = glm::max(lo >> d, glm::ivec2(0)), b = glm::min(hi >> d, glm::ivec2(n - 1));
  BandDepths out;
  // Samples outside the map are +inf: never occluding.
  if ((lo >> d) != a || (hi >> d) != b) out.hi_z = kInf;
  for (int j = a.y; j <= b.y; ++j)
    for (int i = a.x; i <= b.x; ++i) {
      const glm::vec2 v = hsm.texel(l, size_t(j) * size_t(n) + size_t(i));
      out.lo_z = std::min(out.lo_z, v.x);
      out.hi_z = std::max(out.hi_z, v.y);
    }
  return out;
}

// True when the samples [lo, hi] all fail OcclusionTest or all pass it,
// from their depth bounds.
bool uniform_samples(const OcclusionTest& occludes, const BandDepths& z, glm::ivec2 lo, glm::ivec2 hi) {
  if (!(z.lo_z < occludes.z_limit())) return true;   // no sample closer than p: every bit 0
  if (!(z.hi_z < occludes.z_limit())) return false;  // some sample is not closer
  return occludes.box_above(lo, hi, z.lo_z, z.hi_z);  // every sample above p's planes too: every bit 1
}

// Texel of sample k of the block whose lower-left sample is (i, j).
glm::ivec2 block_texel(int i, int j, int k) { return {i + ((k == 1 || k == 2) ? 1 : 0), j + (k >= 2 ? 1 : 0)}; }

}  // namespace

std::pair<glm::ivec2, glm::ivec2> detail::kernel_samples(int n, glm::dvec2 c, glm::dvec2 h) {
  return {{ceil_clamped(c.x - h.x - 1.5, -1, n), ceil_clamped(c.y - h.y - 1.5, -1, n)},
          {floor_clamped(c.x + h.x - 0.5, -2, n - 1) + 1, floor_clamped(c.y + h.y - 0.5, -2, n - 1) + 1}};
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
    kernel_scale = 1.0 / std::max(d.z, ASSM_SPHERE_TILT_MIN_COS);
  } else if (plane == ASSM_PLANE_SUN) {
    plane_origin = p + glm::dvec3(0, 0, 1);
  }
}

bool Receiver::occluded_by(const ShadowMapData& sm, int i, int j) const {
  const float z = sm.at(i, j);
  if (!(z < -p.z - bias)) return false;
  return above_planes(sm.sample_position(i, j, z) - p);
}

double facet_visibility(const LightShape& light, const Receiver& r, Integral integral) {
  const LightPlaneMeasure m = make_measure(r, integral, light);
  if (m.facet == glm::dvec3(0.0)) return 1.0;
  const double above = light_measure(light, m), all = unshadowed_measure(light, m, above);
  return std::abs(all) > 1e-12 ? std::clamp(above / all, 0.0, 1.0) : 1.0;
}

SsmResult ssm_visibility(const ShadowMapData& sm, const Hsm& hsm, const LightShape& light,
                         const Receiver& r, float t, Integral integral) {
  SsmResult res = classify(sm, hsm, light, r);
  if (res.cls == PixelClass::Lit) res.visibility = facet_visibility(light, r, integral);
  if (res.cls != PixelClass::Penumbra) return res;
  res.visibility = contour_visibility(sm, light, r, res.kernel_half, t, integral, &res.edges, &hsm, 0);
  return res;
}

double contour_visibility(const ShadowMapData& sm, const LightShape& light, const Receiver& r,
                          const glm::dvec2& kernel_half, float t, Integral integral, int* edge_count,
                          const Hsm* hsm, int level) {
  const LightPlaneMeasure measure = make_measure(r, integral, light);
  // Lights above the receiver's horizon sum the edges along their chains
  // (core/chain_integral.h): a vertex on a side inside the kernel is shared
  // by two edges, so only those on the kernel's border are ends.
  // The chain's border terms are then the light's measure too.
  // A light that the facet's plane or the horizon clips sums its chains
  // over the polygon of its part above them (clip_to_measure).
  ClipPolygon above;
  const double margin = 1e-3 * std::max(light.half_extent.x, light.half_extent.y);
  const bool clipped_chain = !light.round() && clip_to_measure(light.polygon, measure, margin, above);
  LightPlaneMeasure chain_measure = measure;
  if (clipped_chain) chain_measure.facet = glm::dvec3(0.0);
  const ChainIntegral chain(clipped_chain   ? above.span()
                            : light.round() ? std::span<const glm::dvec2>()
                                            : std::span(light.polygon),
                            chain_measure, clipped_chain);
  const RoundChain round_chain(light.round() ? light.round_axes : glm::dvec2(0.0), measure);
  const double full = chain.usable() ? chain.light_measure() : light_measure(light, measure);
  const double whole = unshadowed_measure(light, measure, full);
  if (!(std::abs(whole) > 1e-12)) return 1.0;  // the light is below the horizon: nothing to shadow
  if (!(std::abs(full) > 1e-12)) return 0.0;   // the light is behind the facet
  const glm::dvec2 c = sm.image_coordinates(r.p);
  // Figure 5b: is the light centre visible? The contour of the block around
  // p's projection p' tells, not a plain depth test.
  const int i0 = int(std::floor(c.x - 0.5)), j0 = int(std::floor(c.y - 0.5));
  const glm::dvec2 q = 2.0 * (c - glm::dvec2(i0 + 1, j0 + 1));
  const bool centre_occluded = inside_contour(block_mask(sm, r, i0, j0), t, glm::vec2(q));
  double visible = centre_occluded ? 0.0 : full;

  // The kernel's blocks, those whose samples all lie outside the map (+inf,
  // never occluding: no contour) left out, so that a kernel far wider than
  // the map (an occluder almost at the light) walks no more than the map.
  // Block i's samples are i and i + 1. A left-out side holds no contour
  // vertex, so the chain ends (chain_end) are unchanged.
  const auto [lo_sample, hi_sample] = kernel_samples(sm.resolution, c, kernel_half);
  const int bi0 = lo_sample.x, bi1 = hi_sample.x - 1, bj0 = lo_sample.y, bj1 = hi_sample.y - 1;
  int count = 0;
  const glm::dvec3 p_plane = r.to_plane(r.p);
  const glm::dvec2 bound = lift_bound(light);
  const double ndc_per_texel = 2.0 / sm.resolution;
  // An end point in light space: its image position in texels, at its
  // holder's depth.
  const auto end_point = [&](int i, int j, const glm::vec2& local, int holder) {
    const glm::ivec2 tx = block_texel(i, j, holder);
    const double z = sm.at(tx.x, tx.y);
    const double u = i + 1 + 0.5 * local.x, v = j + 1 + 0.5 * local.y;
    const double x = u * ndc_per_texel - 1.0, y = v * ndc_per_texel - 1.0;
    const double s = (sm.orthographic ? 1.0 : z) * sm.tan_half;
    return glm::dvec3(x * s, y * s, -z);
  };
  // Its image. The disk facing p of a light with a radius leans from the
  // map's plane, so an occluding sample can lie behind p's plane parallel
  // to it: its image is then +inf, and the rare edges with such an end are
  // clipped from the ends' positions (visibility_terms.h bounded_edge; in
  // double, the images in front of p serve as they are, far or not).
  // Elsewhere an occluder is in front of p by the depth test (W >= the
  // bias), and every edge integrates as it is.
  const bool may_pass_p = light.plane == ASSM_PLANE_SPHERE;
  // An area light's plane frame is light space itself (Receiver::to_plane
  // the identity): its lifts skip the rotation, whose products by 1 and 0
  // change nothing.
  const bool light_frame = r.plane_rot == glm::dmat3(1.0) && r.plane_origin == glm::dvec3(0.0);
  const auto lift = [&](int i, int j, const glm::vec2& local, int holder) {
    if (light_frame && !may_pass_p) {
      const glm::dvec3 x = end_point(i, j, local, holder);
      return plane_image(p_plane, x, x.z - p_plane.z);
    }
    return may_pass_p ? back_project_in_front(r, p_plane, end_point(i, j, local, holder))
                      : back_project(r, p_plane, end_point(i, j, local, holder));
  };
  const auto unbounded_edge = [&](int i, int j, const ContourEdge& ce, glm::dvec2& a, glm::dvec2& b)
                                  __attribute__((noinline, cold)) {
    return bounded_edge(p_plane, {a, r.to_plane(end_point(i, j, ce.a, ce.holder_a)), a.x < kInf},
                        {b, r.to_plane(end_point(i, j, ce.b, ce.holder_b)), b.x < kInf}, bound, a, b);
  };
  // The kernel's blocks in strips of up to 63 blocks: the occlusion bits of
  // a strip's sample rows, then only the blocks whose four samples disagree
  // (the others have no contour edge, figure 4).
  const OcclusionTest occludes(sm, r);
  const LightWedges wedges(sm, light, r);
  // Every contour end of the samples [lo, hi] is lifted at an occluder's
  // depth: where all of them lift beyond one side of the light, none of
  // their edges reaches it (core/light_wedges.h).
  const auto misses_light = [&](glm::ivec2 lo, glm::ivec2 hi, const BandDepths& z) {
    const auto ndc = [&](int i) { return (i + 0.5) * ndc_per_texel - 1.0; };
    return z.lo_z < occludes.z_limit() &&
           wedges.box_misses_light(ndc(lo.x), ndc(hi.x), ndc(lo.y), ndc(hi.y), z.lo_z, occludes.z_limit());
  };
  // The same per block column of a band: block b's samples b and b + 1.
  const auto columns_missing_light = [&](int x0, int blocks, int y0, int y1, const BandDepths& z) -> std::uint64_t {
    if (!(z.lo_z < occludes.z_limit())) return 0u;
    const auto ndc = [&](int i) { return (i + 0.5) * ndc_per_texel - 1.0; };
    return wedges.columns_missing_light(ndc(x0), ndc_per_texel, blocks, ndc(y0), ndc(y1), z.lo_z, occludes.z_limit());
  };
  const auto chain_end = [&](int i, int j, int side) {
    return (side == kLeft && i == bi0) || (side == kRight && i == bi1) || (side == kBottom && j == bj0) ||
           (side == kTop && j == bj1);
  };
  const ContourRules& rules = contour_rules(t);
  // A contour vertex on a side two blocks share ends an edge of one and
  // starts an edge of the other, lifted with the same sample (the chain
  // sums rely on it): a block keeps the lifts of its top and right sides
  // for the block above and the block to its right, by the strip's column.
  // With it, for a light's chain, which of the light's sides (or of a round
  // light's box) the vertex is beyond (ChainIntegral::outside,
  // RoundChain::outside): most edges that reach here have both ends beyond
  // one side and are dropped without a call.
  const bool polygon_chain = chain.usable(), ellipse_chain = !polygon_chain && round_chain.usable();
  // The chain's Lambert terms, summed once at the end (both chains see the
  // receiver from the same point with the same normal).
  LambertTerms chain_terms = chain.terms();
  const auto outside = [&](const glm::dvec2& x) -> std::uint64_t {
    return polygon_chain ? chain.outside(x) : ellipse_chain ? round_chain.outside(x) : 0u;
  };
  // (Whole words, no padding: copies of a padded struct through the stack
  // stalled on store forwarding.)
  struct Lift {
    glm::dvec2 at;
    std::uint64_t out = 0u;
  };
  struct SideLift {
    Lift lift;
    std::int64_t row = std::numeric_limits<std::int64_t>::min();  // the block row that lifted it
  };
  std::array<SideLift, 64> top{};  // by column: the top side's vertex
  SideLift right;                  // the last block's right side
  int right_column = -1;
  const auto block = [&](int i, int j, int column, unsigned mask) {
    const auto end = [&](const glm::vec2& local, int holder, int side) {
      if (side == kBottom && top[size_t(column)].row == j - 1) return top[size_t(column)].lift;
      if (side == kLeft && right.row == j && right_column == column - 1) return right.lift;
      const glm::dvec2 x = lift(i, j, local, holder);
      const Lift l{x, outside(x)};
      if (side == kTop) top[size_t(column)] = {l, j};
      if (side == kRight) right = {l, j}, right_column = column;
      return l;
    };
    const int n = rules.count[mask];
    for (int e = 0; e < n; ++e) {
      const ContourEdge& ce = rules.edges[mask][size_t(e)];
      ++count;
      Lift a = end(ce.a, ce.holder_a, ce.side_a);
      Lift b = end(ce.b, ce.holder_b, ce.side_b);
      if (may_pass_p && !(a.at.x < kInf && b.at.x < kInf)) {
        if (!unbounded_edge(i, j, ce, a.at, b.at)) continue;  // behind p, or outside the light
        a.out = outside(a.at), b.out = outside(b.at);
      }
      if ((a.out & b.out) != 0u) continue;  // beyond one side of the light
      const bool a_end = chain_end(i, j, ce.side_a), b_end = chain_end(i, j, ce.side_b);
      if (polygon_chain)
        chain.edge(a.at, b.at, std::uint32_t(a.out), std::uint32_t(b.out), a_end, b_end, chain_terms);
      else if (ellipse_chain)
        round_chain.edge(a.at, b.at, a_end, b_end, chain_terms);
      else
        visible += edge_measure(a.at, b.at, light, measure);
    }
  };
  for (int x0 = bi0; x0 <= bi1; x0 += 63) {
    const int blocks = std::min(63, bi1 - x0 + 1);
    top.fill(SideLift{});  // a new strip: its columns are other blocks
    right = SideLift{};
    int last_row = std::numeric_limits<int>::min();  // the sample row last tested, and its bits
    std::uint64_t last_bits = 0u;
    const std::uint64_t valid = (std::uint64_t(1) << blocks) - 1u;
    // Bands of kBand block rows whose samples the HSM shows all unoccluded
    // or all occluding have no mixed block: their rows are not tested.
    for (int jb = bj0; jb <= bj1; jb += kBand) {
      const int je = std::min(jb + kBand - 1, bj1);
      std::uint64_t keep = valid;  // the band's block columns that may reach the light
      if (hsm) {
        const glm::ivec2 lo(x0, jb), hi(x0 + blocks, je + 1);
        const BandDepths z = band_depths(*hsm, level, lo, hi);
        if (uniform_samples(occludes, z, lo, hi)) continue;
        if (misses_light(lo, hi, z)) continue;
        keep &= ~columns_missing_light(x0, blocks, jb, je + 1, z);
        if (keep == 0u) continue;  // each column beyond one side, if not all beyond the same
      }
      // The band's sample rows jb .. je + 1; its first is the last one of
      // the band before when that was walked.
      std::array<std::uint64_t, kBand + 1> rows;
      const bool kept = last_row == jb;
      if (kept) rows[0] = last_bits;
      occludes.band_bits(x0, blocks + 1, kept ? jb + 1 : jb, je + 1, rows.data() + (kept ? 1 : 0));
      std::uint64_t lower = rows[0];
      for (int j = jb; j <= je; ++j) {
        const std::uint64_t upper = rows[size_t(j + 1 - jb)];
        // Block b's samples are bits b, b + 1 of the lower and upper rows.
        std::uint64_t mixed = ((lower ^ (lower >> 1)) | (upper ^ (upper >> 1)) | (lower ^ upper)) & keep;
        while (mixed != 0u) {
          const int b = std::countr_zero(mixed);
          mixed &= mixed - 1u;
          const unsigned mask = unsigned(lower >> b & 1u) | unsigned(lower >> (b + 1) & 1u) << 1 |
                                unsigned(upper >> (b + 1) & 1u) << 2 | unsigned(upper >> b & 1u) << 3;
          block(x0 + b, j, b, mask);
        }
        lower = upper;
      }
      last_row = je + 1;
      last_bits = lower;
    }
  }
  visible += chain_terms.sum();
  if (edge_count) *edge_count = count;
  // The centre test works in the image, the integration on the light plane;
  // where an edge near p' joins samples of different depths they can
  // disagree, and the sum then lands a whole light outside [0, 1]. The
  // edges add -occluded when the centre is visible and +visible when it is
  // not, so there the other start is the consistent one (as in GLSL).
  double v = visible / full;
  constexpr double kSlack = ASSM_CENTRE_SLACK;
  if (!centre_occluded && v > 1.0 + kSlack) v -= 1.0;
  if (centre_occluded && v < -kSlack) v += 1.0;
  return std::clamp(v, 0.0, 1.0) * (full / whole);
}

}  // namespace assm
