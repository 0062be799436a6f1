#pragma once
// Fitting a light's shadow map to what the camera sees. The paper's section 8
// suggests increasing the effective shadow-map resolution; like Lauritzen et
// al.'s sample distribution shadow maps (2011), the map's window is cut down
// to the light-space extent of the receivers in the camera's G-buffer,
// widened by how far an occluder that shadows them can project from them.
//
// Image coordinates: a light-space point (x, y, z) at depth d = -z has the
// image coordinate (x, y) / d in a perspective map (the map spans
// [-half_extent, half_extent]^2) and (x, y) in an orthographic one.
#include "core/light_frustum.h"
#include "core/scene.h"

#include <glm/vec2.hpp>

#include <algorithm>

namespace assm {

// The receivers' extent in a light view's image coordinates and their
// largest depth (filled by the GPU from the G-buffer).
struct ReceiverWindow {
  glm::vec2 lo{1e30f}, hi{-1e30f};
  float depth_max = 0.0f;
  bool empty() const { return !(lo.x <= hi.x && lo.y <= hi.y); }
  // The largest image coordinate max(|x|, |y|) of a receiver (0 if none).
  float widest() const {
    return empty() ? 0.0f : std::max(std::max(-lo.x, -lo.y), std::max(hi.x, hi.y));
  }
};

// A lower bound of the depth of the points of the box `mesh_box`, moved into
// light space by `light_from_mesh`, whose image coordinate lies in [lo, hi]
// and whose depth lies in [z_near, z_far]; +inf when there are none. Exact
// (the minimum of the depth over the convex intersection, found at its
// vertices: box edges clipped to the window's pyramid, the pyramid's edges
// clipped to the box) up to a padding of the box by a 1e-5 of its size.
float nearest_depth_in_window(const glm::mat4& light_from_mesh, const Bounds& mesh_box, glm::vec2 lo,
                              glm::vec2 hi, bool orthographic, float z_near, float z_far);

// How far from a receiver at depth d_p an occluder at depth z can project
// (image units, per axis): by eq. (1)'s similar triangles, the light's
// half-extent e times (1/z - 1/d_p) in perspective, the tangent of the sun's
// half angle times (d_p - z) in orthographic maps.
glm::vec2 occluder_reach(glm::vec2 light_half_extent, float z, float depth_max, bool orthographic);

// The frustum `scene_fit` (fitted to the scene's bounds) cut down to the
// receivers of `w`, widened by the reach of the casters of `scene` that can
// shadow them, so that no occluder of a visible receiver leaves the map.
// Perspective windows stay centred on the light's axis (the shaders' and the
// light plane's frame); orthographic ones are re-centred. Never larger than
// `scene_fit`; returned unchanged for point-light cube faces and empty
// windows. light_half_extent: e above, (0, 0) for hard shadows.
ShadowFrustum fit_to_receivers(const ShadowFrustum& scene_fit, const ReceiverWindow& w, const Scene& scene,
                               glm::vec2 light_half_extent);

// The fitted window `f` made to stand still as the camera moves (texel
// snapping: Valient's stable cascaded shadow maps, as in MJP's and Unity's
// write-ups). Its half-width is rounded up to the ladder anchor.half_extent
// x 2^(-k/4), k = 0, 1, ...; an orthographic window's centre is moved, from
// `anchor`'s (the light's map without a camera, which does not move), by
// whole texels of `resolution`, and the window widened to still hold f's.
// A camera move that changes neither the ladder step nor the snapped
// centre then leaves every texel of the map as it was, and a zoom changes
// it only at a step. Cube faces come back unchanged.
ShadowFrustum stabilise(const ShadowFrustum& f, const ShadowFrustum& anchor, int resolution);

}  // namespace assm
