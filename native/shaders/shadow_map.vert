#include "gpu_types.h"
// Shadow map from the light centre (paper section 3).
layout(location = 0) in vec3 in_position;
layout(std140, binding = ASSM_UBO_LIGHT) uniform LightBlock { LightParams light; };
uniform mat4 u_model;
out float v_depth;

void main() {
  vec4 world = u_model * vec4(in_position, 1.0);
  // Linear depth: distance to the light plane along its axis (z_s of the paper).
  v_depth = -(light.shadow_view * world).z;
  gl_Position = light.shadow_view_proj * world;
}
