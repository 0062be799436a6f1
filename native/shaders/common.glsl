#include "gpu_types.h"

layout(std140, binding = ASSM_UBO_FRAME) uniform FrameBlock { FrameParams frame; };
layout(std140, binding = ASSM_UBO_LIGHT) uniform LightBlock { LightParams light; };

const float PI = 3.14159265358979;

// The cube face (0..5: +X -X +Y -Y +Z -Z) that owns the direction d.
int cube_face(vec3 d) {
  vec3 a = abs(d);
  if (a.x >= a.y && a.x >= a.z) return d.x >= 0.0 ? 0 : 1;
  if (a.y >= a.z) return d.y >= 0.0 ? 2 : 3;
  return d.z >= 0.0 ? 4 : 5;
}

// Whether this shadow map shades the receiver at world point x: every
// receiver, those of its cube face for point lights, or its share of a
// centre map and its rim (core/light_frustum.h add_rim_view) by the image
// coordinate (a receiver behind the light plane, unlit, to the centre).
bool map_owns(vec3 x) {
  int face = int(light.cube_face);
  if (face >= 0) return cube_face(x - light.position_type.xyz) == face;
  if (!(light.coverage_to < ASSM_COVERAGE_ALL)) return true;
  vec3 q = (light.shadow_view * vec4(x, 1.0)).xyz;
  float m = -q.z > 0.0 ? max(abs(q.x), abs(q.y)) / -q.z : 0.0;
  return m >= light.coverage_from && m < light.coverage_to;
}

// Whether this map shares the light's receivers with other maps (a cube
// face, a centre map or its rim).
bool map_shares_receivers() {
  return int(light.cube_face) >= 0 || light.coverage_from > 0.0 || light.coverage_to < ASSM_COVERAGE_ALL;
}

// Whether this shadow map holds the receiver at world point x: inside its
// frustum, so its depth test means something.
bool map_covers(vec3 x) {
  vec4 c = light.shadow_view_proj * vec4(x, 1.0);
  return c.w > 0.0 && all(lessThanEqual(abs(c.xyz), vec3(c.w)));
}
