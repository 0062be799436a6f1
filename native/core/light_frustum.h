#pragma once
// The shadow map's frustum for one light (paper section 3): seen from the
// light's centre, near plane and borders parallel to the light, so that a
// shadow-map depth is the distance to the light plane, the z of eq. (1).
#include "core/scene.h"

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

// World-space width of one shadow-map texel at light-space depth z.
float shadow_texel_size(const ShadowFrustum& f, int resolution, float z);

}  // namespace assm
