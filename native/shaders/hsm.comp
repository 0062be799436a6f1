// Min/max hierarchical shadow map (paper section 3): level 0 copies the
// shadow map's depth as (min, max); each next level reduces 2x2 texels.
#include "gpu_types.h"

layout(local_size_x = ASSM_COMPUTE_GROUP, local_size_y = ASSM_COMPUTE_GROUP) in;
layout(binding = ASSM_TEX_SHADOW_MAP) uniform sampler2D shadow_map;
layout(rg32f, binding = ASSM_IMG_FINER) uniform readonly image2D src;   // level - 1
layout(rg32f, binding = ASSM_IMG_COARSER) uniform writeonly image2D dst;  // level
uniform int u_level;

void main() {
  ivec2 t = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(t, imageSize(dst)))) return;
  if (u_level == 0) {
    float z = texelFetch(shadow_map, t, 0).r;
    imageStore(dst, t, vec4(z, z, 0.0, 0.0));
    return;
  }
  ivec2 n = imageSize(src);
  vec2 b = vec2(1.0 / 0.0, -1.0 / 0.0);
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) {
      ivec2 c = 2 * t + ivec2(i, j);
      if (all(lessThan(c, n))) {
        vec2 v = imageLoad(src, c).rg;
        b = vec2(min(b.x, v.x), max(b.y, v.y));
      }
    }
  imageStore(dst, t, vec4(b, 0.0, 0.0));
}
