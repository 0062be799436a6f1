#pragma once
// Section 4.2's back-projection as half-spaces: the plane through the
// receiver p and one side of the light splits light space in two, and a
// point between p and the light plane lifts (back-projects from p) beyond
// that side exactly when it lies on the far side of the plane. A contour
// edge whose two ends both lift beyond one side of the (convex) light misses
// it and adds nothing to the radial integration, whatever the measure.
//
// Most of a kernel's contour edges are such: the kernel is sized by z_min
// (eq. 1), and occluder texels nearer p lift outside the light. The walk
// tests whole bands of blocks at once: each plane's value at a map sample
// (x, y in NDC, depth z) is multilinear in x, y and z, so the 8 corners of
// the band's box (its samples' NDC range and its occluders' depth range)
// bound it; and the columns of a band that the whole box does not cull,
// whose bounds are linear in the column, one prefix or suffix of columns
// per side.
#include "core/radial_integration.h"
#include "core/soft_visibility.h"

#include <array>
#include <cstdint>

namespace assm {

class LightWedges {
 public:
  // For receiver r on map sm (any HSM level: only its projection is read).
  LightWedges(const ShadowMapData& sm, const LightShape& light, const Receiver& r);
  // True when every point of the box [x0, x1] x [y0, y1] (NDC) x [z0, z1]
  // (depth) lifts beyond one side of the light, so that no contour edge
  // with ends in the box (at occluder depths in [z0, z1]) reaches it.
  bool box_misses_light(double x0, double x1, double y0, double y1, double z0, double z1) const;
  // Bit b set (b < n <= 64) where box_misses_light holds for the column
  // [x + b dx, x + (b + 1) dx] of the box (dx > 0), by a margin: a band
  // whose whole box reaches the light mostly does so through a few of its
  // columns, and the walk then lifts only their blocks' contour ends.
  std::uint64_t columns_missing_light(double x, double dx, int n, double y0, double y1, double z0, double z1) const;

 private:
  // value(x, y, z) = (a x + b y) z' + c z + d, z' = z (1 for an orthographic
  // map): a plane's signed value at the map sample of NDC (x, y), depth z.
  struct Plane {
    double a = 0.0, b = 0.0, c = 0.0, d = 0.0;
  };
  static constexpr int kMaxSides = int(kMaxClipVertices);  // a light polygon's corners at most
  bool ortho_ = false;
  Plane towards_light_;  // > 0: between p and the light plane (where the half-spaces hold)
  std::array<Plane, kMaxSides> beyond_{};  // < 0: lifts beyond side k
  int sides_ = 0;

  bool all_below(const Plane& q, double x0, double x1, double y0, double y1, double z0, double z1, double sign) const;
  std::uint64_t columns_below(const Plane& q, double x, double dx, int n, double y0, double y1, double z0, double z1,
                              double sign) const;
};

}  // namespace assm
