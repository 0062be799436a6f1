// Pull-push reconstruction of the sparse v-buffer (section 5.2, after
// Gortler et al. 1996); CPU reference and definition: core/pull_push.h.
//   u_mode 0: pack   fine <- (v-buffer, weight)                  (level 0)
//   u_mode 1: pull   coarse <- tent-weighted mean of fine's 4x4, weight min(1, sum)
//   u_mode 2: push   fine.v <- w v + (1 - w) bilinear(coarse.v)
//   u_mode 3: push into the v-buffer itself (level 0)
// The pyramid's grid is anchored to the world: the finer level's texel p
// sits at p + u_fine_origin on the grid (the origin at level 0, else 0).
#include "common.glsl"

layout(local_size_x = ASSM_COMPUTE_GROUP, local_size_y = ASSM_COMPUTE_GROUP) in;
layout(rg32f, binding = ASSM_IMG_FINER) uniform image2D fine;
layout(rg32f, binding = ASSM_IMG_COARSER) uniform image2D coarse;
layout(r32f, binding = ASSM_IMG_V_BUFFER) uniform image2D v_buffer;
layout(r32f, binding = ASSM_IMG_WEIGHT) uniform image2D weight;
uniform int u_mode;
uniform ivec2 u_size;         // the level being written
uniform ivec2 u_read_size;    // the level read: the finer one (pull), the coarser one (push)
uniform ivec2 u_fine_origin;  // the finer level's texel (0, 0) on the grid

void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(p, u_size))) return;
  if (u_mode == 0) {
    imageStore(fine, p, vec4(imageLoad(v_buffer, p).r, imageLoad(weight, p).r, 0.0, 0.0));
  } else if (u_mode == 1) {
    ivec2 fs = u_read_size;
    // The tent (1, 3, 3, 1) / 4 per axis over fine texels 2p - 1 .. 2p + 2.
    const float tent[4] = float[](0.25, 0.75, 0.75, 0.25);
    float sw = 0.0, sv = 0.0;
    for (int k = 0; k < 16; ++k) {
      ivec2 d = ivec2(k & 3, k >> 2) - 1;
      ivec2 q = 2 * p + d - u_fine_origin;
      if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, fs))) continue;
      vec2 c = imageLoad(fine, q).rg;
      float h = tent[d.x + 1] * tent[d.y + 1] * c.y;
      sw += h;
      sv += h * c.x;
    }
    imageStore(coarse, p, vec4(sw > 0.0 ? sv / sw : 0.0, min(sw, 1.0), 0.0, 0.0));
  } else {
    ivec2 cs = u_read_size;
    vec2 c = (vec2(p + u_fine_origin) + 0.5) * 0.5 - 0.5;
    ivec2 c0 = ivec2(floor(c));
    vec2 f = c - vec2(c0);
    float v00 = imageLoad(coarse, clamp(c0, ivec2(0), cs - 1)).r;
    float v10 = imageLoad(coarse, clamp(c0 + ivec2(1, 0), ivec2(0), cs - 1)).r;
    float v01 = imageLoad(coarse, clamp(c0 + ivec2(0, 1), ivec2(0), cs - 1)).r;
    float v11 = imageLoad(coarse, clamp(c0 + ivec2(1, 1), ivec2(0), cs - 1)).r;
    float up = (1.0 - f.y) * ((1.0 - f.x) * v00 + f.x * v10) + f.y * ((1.0 - f.x) * v01 + f.x * v11);
    vec2 here = imageLoad(fine, p).rg;
    float v = here.y * here.x + (1.0 - here.y) * up;
    if (u_mode == 3) imageStore(v_buffer, p, vec4(v));
    else imageStore(fine, p, vec4(v, 1.0, 0.0, 0.0));
  }
}
