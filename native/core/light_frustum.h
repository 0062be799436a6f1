#pragma once
// The shadow map's frustum for one light (paper section 3): seen from the
// light's centre, near plane and borders parallel to the light, so that a
// shadow-map depth is the distance to the light plane, the z of eq. (1).
#include "core/scene.h"

#include <glm/mat4x4.hpp>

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
};

// Widest perspective shadow frustum (tan of the half angle): beyond it a
// single map wastes its resolution; later issues add cube maps for points.
inline constexpr float kMaxShadowTan = 4.0f;

// Fits the frustum of `light` to the world bounds of the scene.
ShadowFrustum fit_shadow_frustum(const Light& light, const Bounds& scene_bounds);

// World-space width of one shadow-map texel at light-space depth z.
float shadow_texel_size(const ShadowFrustum& f, int resolution, float z);

}  // namespace assm
