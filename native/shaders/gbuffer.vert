#include "gpu_types.h"
// Camera G-buffer: world position, shading normal and albedo per pixel.
layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;

layout(std140, binding = ASSM_UBO_FRAME) uniform FrameBlock { FrameParams frame; };
uniform mat4 u_model;
uniform mat3 u_normal_matrix;

out vec3 v_world;
out vec3 v_normal;

void main() {
  vec4 world = u_model * vec4(in_position, 1.0);
  v_world = world.xyz;
  v_normal = u_normal_matrix * in_normal;
  gl_Position = frame.view_proj * world;
}
