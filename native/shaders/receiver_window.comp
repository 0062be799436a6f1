// The receivers' window in a light view (core/shadow_fit.h): the extent of
// the covered G-buffer pixels in the map's image coordinates ((x, y) / d in
// perspective, (x, y) in orthographic maps) and their largest depth d, by
// atomics on order-preserving keys of the floats, one per work group.
#include "common.glsl"

layout(local_size_x = ASSM_COMPUTE_GROUP, local_size_y = ASSM_COMPUTE_GROUP) in;
layout(binding = ASSM_TEX_POSITION) uniform sampler2D g_position;
// min x, min y, max x, max y, max depth.
layout(std430, binding = ASSM_SSBO_RECEIVER_WINDOW) buffer Window { uint keys[5]; };
uniform mat4 u_view;
uniform bool u_ortho;
uniform float u_z_near;

shared uint s_keys[5];

// Order-preserving: a < b as floats <=> key(a) < key(b) as uints.
uint key(float f) {
  uint b = floatBitsToUint(f);
  return (b & 0x80000000u) != 0u ? ~b : b | 0x80000000u;
}

void main() {
  uint i = gl_LocalInvocationIndex;
  if (i < 5u) s_keys[i] = i < 2u ? 0xFFFFFFFFu : 0u;
  barrier();
  ivec2 px = ivec2(gl_GlobalInvocationID.xy);
  if (all(lessThan(px, ivec2(frame.size.xy)))) {
    vec4 pos = texelFetch(g_position, px, 0);
    vec3 q = (u_view * vec4(pos.xyz, 1.0)).xyz;
    float d = -q.z;
    if (pos.w > 0.0 && (u_ortho || d > u_z_near)) {
      vec2 c = u_ortho ? q.xy : q.xy / d;
      atomicMin(s_keys[0], key(c.x));
      atomicMin(s_keys[1], key(c.y));
      atomicMax(s_keys[2], key(c.x));
      atomicMax(s_keys[3], key(c.y));
      atomicMax(s_keys[4], key(d));
    }
  }
  barrier();
  if (i == 0u) {
    atomicMin(keys[0], s_keys[0]);
    atomicMin(keys[1], s_keys[1]);
    atomicMax(keys[2], s_keys[2]);
    atomicMax(keys[3], s_keys[3]);
    atomicMax(keys[4], s_keys[4]);
  }
}
