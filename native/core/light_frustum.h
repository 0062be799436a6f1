#pragma once
// The shadow map's frustum for one light (paper section 3): seen from the
// light's centre, near plane and borders parallel to the light, so that a
// shadow-map depth is the distance to the light plane, the z of eq. (1).
#include "core/scene.h"
#include "shaders/gpu_types.h"

#include <glm/mat4x4.hpp>

#include <vector>

namespace assm {

struct ShadowFrustum {
  bool valid = false;         // false: nothing of the scene faces the light
  bool orthographic = false;  // sun lights
  glm::mat4 view{1.0f};       // world -> light space (looks down -Z)
  glm::mat4 projection{1.0f}; // light space -> clip
  float z_near = 0.0f;        // z_n of the paper
  float z_far = 0.0f;
  // Half-width of the near plane over z_n (perspective: tan of the half
  // angle) or the half-width in metres (orthographic). w_n = 2 z_n tan.
  float half_extent = 0.0f;
  int cube_face = -1;         // point lights: the face 0..5 (+X -X +Y -Y +Z -Z), else -1
  // The receivers this map shades, by their image coordinate m =
  // max(|x|, |y|) / d: owns_from <= m < owns_to (a centre map and its rim,
  // add_rim_view); every receiver by default.
  float owns_from = 0.0f, owns_to = float(ASSM_COVERAGE_ALL);
};

// Widest perspective shadow frustum (tan of the half angle): beyond it a
// single map wastes its resolution; later issues add cube maps for points.
inline constexpr float kMaxShadowTan = 4.0f;

// Fits the frustum of `light` to the world bounds of the scene (for point
// lights: one map aimed at the scene, see shadow_views for the cube).
// camera: for a sun, the map covers across its direction only what this
// camera sees of the scene (all of the scene without one).
ShadowFrustum fit_shadow_frustum(const Light& light, const Bounds& scene_bounds, const Camera* camera = nullptr);

// The part of the scene's bounds inside the camera frustum's bounding box
// (empty when they do not meet).
Bounds visible_bounds(const Camera& camera, const Bounds& scene_bounds);

// The shadow maps a light needs: one for area, spot and sun lights; six for
// point lights, the faces of a cube map around the light, each a perspective
// frustum of tan half angle ASSM_CUBE_FACE_TAN (wider than the cube's 1, so
// that a kernel near a face border stays inside the face that owns the
// receiver: no seam) owning the receivers in its cube face. Faces that see
// nothing of the scene are left out.
std::vector<ShadowFrustum> shadow_views(const Light& light, const Bounds& scene_bounds,
                                        const Camera* camera = nullptr);

// An area light shines over its whole hemisphere and a spot light over its
// cone, wider than one map can hold (kMaxShadowTan). Where their receivers
// reach further (`receivers_tan`: the largest image coordinate
// max(|x|, |y|) / d of a receiver in `views[0]`), this adds a rim map with
// the same view, so its near plane is still parallel to the light as
// section 3 needs, and the tan ASSM_RIM_SHADOW_TAN, over the depths of
// `scene_fit` (the centre's frustum before any fit to the receivers). The
// centre then shades the receivers within its tan / ASSM_CUBE_FACE_TAN (a
// margin for kernels near the seam, as cube faces have), the rim the
// others. A receiver beyond the rim is in no map, and the passes leave it
// unlit rather than count it lit (render/light_params.h map_covers). Does
// nothing for other lights and when the centre holds every receiver.
void add_rim_view(std::vector<ShadowFrustum>& views, const ShadowFrustum& scene_fit, const Light& light,
                  float receivers_tan);

// The largest image coordinate max(|x|, |y|) / d of the corners of `b` in
// the perspective view `f`: what its receivers may need without a fit to
// the camera's (a corner at or behind the near plane counts as infinite).
float bounds_tan(const ShadowFrustum& f, const Bounds& b);

// World-space width of one shadow-map texel at light-space depth z.
float shadow_texel_size(const ShadowFrustum& f, int resolution, float z);

}  // namespace assm
