// Section 5.2's s_scr window for eq. (6): the smallest of penumbra_size.comp's
// s_scr within ASSM_PENUMBRA_WINDOW_RADIUS of each pixel (why:
// core/screen_selection.h's window_minimum, the CPU's twin), along one axis,
// ASSM_WINDOW_AXIS 0 the rows and 1 the columns. The rows' minimum then
// the columns' is the square's: 2 (2r + 1) fetches a pixel, not (2r + 1)^2
// (1089 at the largest pattern, 16).
#include "common.glsl"

layout(local_size_x = ASSM_BLOCK, local_size_y = ASSM_BLOCK) in;
layout(binding = ASSM_TEX_PENUMBRA_SIZE) uniform sampler2D sizes;                // R32F, +inf off the penumbra
layout(r32f, binding = ASSM_IMG_PENUMBRA_SIZE) uniform writeonly image2D window;  // R32F

void main() {
  ivec2 px = ivec2(gl_GlobalInvocationID.xy);
  ivec2 size = ivec2(frame.size.xy);
  if (any(greaterThanEqual(px, size))) return;
  int radius = ASSM_PENUMBRA_WINDOW_RADIUS(int(light.pattern_size));
  ivec2 step = ASSM_WINDOW_AXIS == 0 ? ivec2(1, 0) : ivec2(0, 1);
  int at = ASSM_WINDOW_AXIS == 0 ? px.x : px.y, n = ASSM_WINDOW_AXIS == 0 ? size.x : size.y;
  float s = texelFetch(sizes, px, 0).r;  // the window holds px
  for (int k = max(at - radius, 0); k <= min(at + radius, n - 1); ++k)
    s = min(s, texelFetch(sizes, px + (k - at) * step, 0).r);
  imageStore(window, px, vec4(s));
}
