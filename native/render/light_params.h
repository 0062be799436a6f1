#pragma once
// Translates a core Light (Blender units) into the GPU's LightParams:
// emitted radiance / intensity / irradiance as Cycles computes it
// (core/light_units.h) and the shadow frustum (core/light_frustum.h).
#include "core/light_frustum.h"
#include "core/scene.h"
#include "core/soft_visibility.h"
#include "shaders/gpu_types.h"

namespace assm::render {

// `contour_t` and `integral` (ASSM_INTEGRAL_*) configure the soft methods.
gpu::LightParams make_light_params(const Light& light, const ShadowFrustum& frustum,
                                   bool shadowed, int shadow_map_size, float bias_scale,
                                   float contour_t = 0.0f, int integral = ASSM_INTEGRAL_WEIGHTED);

// The radius of a round light's disk: point and spot radius, tan of half
// the sun's angular diameter; half the larger side of an area light.
double soft_light_radius(const Light& light);
// The widest sun a shadow map can represent: its disk of directions lies on
// the plane at unit distance (ASSM_PLANE_SUN), where a direction theta off
// the axis lands tan(theta) away, so a 180 degree sun would need an
// infinite plane. Wider suns shadow as this one (with a warning).
inline constexpr float kMaxSunAngle = 1.5707964f;  // 90 degrees
float shadow_sun_angle(const Light& light);
// The light's half-extent in its shadow map's image units per unit of
// 1/depth (area: half its sides; point and spot: the radius) or per unit of
// depth (sun: tan of the half angle): the e of core/shadow_fit.h.
glm::vec2 occluder_extent(const Light& light);
// Whether the light has a size, so that its shadows are soft.
bool has_soft_shadows(const Light& light);

// The light polygon of `p` for the CPU reference (core/soft_visibility.h).
LightShape light_shape(const gpu::LightParams& p);

// A receiver at world point `world` with world shading normal `normal` and
// facet normal `facet` (the G-buffer's; equal to `normal`, or 0, where the
// two agree; kept only for the irradiance measure, Receiver::facet) in the
// light space of `p`'s shadow map, with the depth bias and
// back-projection plane the GLSL's receiver_at() computes.
Receiver light_space_receiver(const gpu::LightParams& p, const glm::vec3& world, const glm::vec3& normal,
                              const glm::vec3& facet = glm::vec3(0.0f));

// Whether `p`'s map shades the receiver at world point x: every receiver,
// those of its cube face for point lights, those of its share of a centre
// map and its rim (core/light_frustum.h add_rim_view; common.glsl map_owns).
bool map_owns(const gpu::LightParams& p, const glm::vec3& x);

// Whether `p`'s map shares the light's receivers with other maps (a cube
// face, a centre map or its rim).
bool map_shares_receivers(const gpu::LightParams& p);

// Whether `p`'s map holds the receiver at world point x: inside its frustum,
// so its depth test means something (common.glsl map_covers).
bool map_covers(const gpu::LightParams& p, const glm::vec3& x);

// The visibility of a receiver (x, n) that the map owns but does not hold:
// nothing is known of its occluders, so it is never counted lit. 0 where
// the light reaches it, 1 where the light does not (unlit: the Visibility
// pass's convention) (lighting.glsl uncovered_visibility).
float uncovered_visibility(const gpu::LightParams& p, const glm::vec3& x, const glm::vec3& n);

}  // namespace assm::render
