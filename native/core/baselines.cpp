// The baselines on the CPU: [GBP06] back-projection and PCSS (Fernando
// 2005). The GLSL twin is native/shaders/baselines.glsl.
#include "core/soft_visibility.h"
#include "core/visibility_terms.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace assm {
using namespace detail;

double gbp06_visibility(const ShadowMapData& sm, const Hsm& hsm, const LightShape& light,
                        const Receiver& r, Integral integral) {
  return gbp06_visibility(sm, light, r, integral, classify(sm, hsm, light, r));
}

double gbp06_visibility(const ShadowMapData& sm, const LightShape& light, const Receiver& r, Integral integral,
                        const SsmResult& k) {
  if (k.cls == PixelClass::Lit) return facet_visibility(light, r, integral);
  if (k.cls != PixelClass::Penumbra) return k.visibility;
  const LightPlaneMeasure measure = make_measure(r, integral, light);
  const double full = light_measure(light, measure);
  const double whole = unshadowed_measure(light, measure, full);
  if (!(std::abs(whole) > 1e-12)) return 1.0;
  if (!(std::abs(full) > 1e-12)) return 0.0;  // the light is behind the facet
  const glm::dvec2 c = sm.image_coordinates(r.p);
  const glm::dvec2 h = k.kernel_half;
  // Only the kernel's texels inside the map can occlude (a kernel far wider
  // than the map walks no more than the map).
  const int last = sm.resolution - 1;
  const auto texel_range = [&](double lo, double hi) {
    return glm::ivec2(floor_clamped(lo, 0, last + 1), floor_clamped(hi, -1, last));
  };
  const glm::ivec2 ti = texel_range(c.x - h.x, c.x + h.x), tj = texel_range(c.y - h.y, c.y + h.y);
  const int i0 = ti.x, i1 = ti.y, j0 = tj.x, j1 = tj.y;
  // Back-projected border of texel column/row u at depth z (x or y) onto
  // a light plane parallel to the map's (area and sun lights).
  const glm::dvec3 pp = r.to_plane(r.p);
  const glm::dvec2 bound = lift_bound(light);
  const auto border = [&](double u, double z, int axis) {
    const double ndc = u / sm.resolution * 2.0 - 1.0;
    const double w = ndc * sm.tan_half * (sm.orthographic ? 1.0 : z);
    const double k2 = -pp.z / (-z - r.plane_origin.z - pp.z);
    return pp[axis] + (w - r.plane_origin[axis] - pp[axis]) * k2;
  };
  double occluded = 0.0;
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      if (!r.occluded_by(sm, i, j)) continue;
      const double z = sm.at(i, j);
      double x0 = border(i, z, 0), x1 = border(i + 1, z, 0);
      double y0 = border(j, z, 1), y1 = border(j + 1, z, 1);
      // Gap filling: stretch each side to the neighbour's back-projection.
      if (r.occluded_by(sm, i - 1, j)) x0 = std::min(x0, border(i, sm.at(i - 1, j), 0));
      if (r.occluded_by(sm, i + 1, j)) x1 = std::max(x1, border(i + 1, sm.at(i + 1, j), 0));
      if (r.occluded_by(sm, i, j - 1)) y0 = std::min(y0, border(j, sm.at(i, j - 1), 1));
      if (r.occluded_by(sm, i, j + 1)) y1 = std::max(y1, border(j + 1, sm.at(i, j + 1), 1));
      ClipPolygon texel;  // its back-projection, counter-clockwise
      if (light.plane == ASSM_PLANE_SPHERE) {
        // A tilted plane: the corners one by one, no gap filling (as in
        // GLSL), within the lift bound (visibility_terms.h bounded_edge).
        const auto corner = [&](double u, double v) {
          const double x = u / sm.resolution * 2.0 - 1.0, y = v / sm.resolution * 2.0 - 1.0;
          return lift_point(r, pp, {x * sm.tan_half * z, y * sm.tan_half * z, -z}, bound);
        };
        const std::array<LiftedPoint, 4> cs = {corner(i, j), corner(i + 1, j), corner(i + 1, j + 1), corner(i, j + 1)};
        if (cs[0].bounded && cs[1].bounded && cs[2].bounded && cs[3].bounded) {
          for (const LiftedPoint& l : cs) texel.push(l.at);
        } else {
          const std::array<glm::dvec3, 4> planes = {cs[0].plane, cs[1].plane, cs[2].plane, cs[3].plane};
          bounded_polygon(pp, planes, bound, texel);
        }
      } else {
        for (const glm::dvec2& v : {glm::dvec2(x0, y0), {x1, y0}, {x1, y1}, {x0, y1}}) texel.push(v);
      }
      if (texel.n < 3) continue;  // wholly behind p's plane or beyond the bound
      if (light.round()) {
        // Inside the ellipse: the texel's edges plus the light if it holds the centre.
        const size_t n = texel.n;
        bool holds = true;
        for (size_t e = 0; e < n; ++e) holds = holds && cross(texel.v[(e + 1) % n] - texel.v[e], -texel.v[e]) >= 0.0;
        double m = holds ? full : 0.0;
        for (size_t e = 0; e < n; ++e)
          m += round_edge_contribution(texel.v[e], texel.v[(e + 1) % n], light.round_axes, measure);
        occluded += m;
        continue;
      }
      ClipPolygon clipped;
      clip_to_convex(texel.span(), light.polygon, clipped);
      occluded += measure(clipped.span());
    }
  return std::clamp(1.0 - occluded / full, 0.0, 1.0) * (full / whole);
}

double pcss_visibility(const ShadowMapData& sm, const Hsm& hsm, const LightShape& light, const Receiver& r) {
  const double zp = -r.p.z;
  const double z_min = hsm.at(hsm.top(), 0, 0).x;
  if (!(z_min < zp - r.bias)) return 1.0;
  const glm::dvec2 c = sm.image_coordinates(r.p);
  const auto grid = [&](const glm::dvec2& half, int cap, auto&& visit) {
    // Clamped as doubles: a kernel far wider than the map must not overflow int.
    const int nx = int(std::clamp(std::ceil(2.0 * half.x) + 1.0, 1.0, double(cap)));
    const int ny = int(std::clamp(std::ceil(2.0 * half.y) + 1.0, 1.0, double(cap)));
    const auto texel = [&](double u) { return floor_clamped(u, -1, sm.resolution); };
    for (int b = 0; b < ny; ++b)
      for (int a = 0; a < nx; ++a) {
        const double u = c.x + (nx > 1 ? (2.0 * a / (nx - 1) - 1.0) * half.x : 0.0);
        const double v = c.y + (ny > 1 ? (2.0 * b / (ny - 1) - 1.0) * half.y : 0.0);
        visit(texel(u), texel(v));  // outside the map: +inf
      }
  };
  const KernelBox search = kernel_box(sm, light, r, z_min);
  double sum = 0.0;
  int blockers = 0;
  grid(search.half, kPcssSearchSamples, [&](int i, int j) {
    if (r.occluded_by(sm, i, j)) {
      sum += sm.at(i, j);
      ++blockers;
    }
  });
  if (blockers == 0) return 1.0;
  const KernelBox filter = kernel_box(sm, light, r, sum / blockers);  // the penumbra estimate
  int lit = 0, total = 0;
  grid(glm::max(filter.half, glm::dvec2(0.5)), kPcssFilterSamples, [&](int i, int j) {
    lit += !r.occluded_by(sm, i, j);
    ++total;
  });
  return double(lit) / total;
}

}  // namespace assm
