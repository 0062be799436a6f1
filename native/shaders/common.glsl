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
// receiver, or those of its cube face for point lights.
bool map_owns(vec3 x) {
  int face = int(light.plane.y);
  return face < 0 || cube_face(x - light.position_type.xyz) == face;
}
