// Section 5.2's eq. (4) and (5) at every penumbra pixel of ADAPTIVE, +inf
// elsewhere: penumbra_window.comp then takes the smallest around each pixel
// for penumbra_selection.comp (why: core/screen_selection.h's
// window_minimum). CPU: the first of
// cpu/soft_shadow_pass.cpp's two steps.
#include "common.glsl"
#include "lighting.glsl"
#include "soft_visibility.glsl"
#include "screen_selection.glsl"

layout(local_size_x = ASSM_BLOCK, local_size_y = ASSM_BLOCK) in;
layout(binding = ASSM_TEX_POSITION) uniform sampler2D g_position;
layout(binding = ASSM_TEX_NORMAL) uniform sampler2D g_normal;
layout(binding = ASSM_TEX_FACET) uniform sampler2D g_facet;
layout(r32f, binding = ASSM_IMG_PENUMBRA_SIZE) uniform writeonly image2D sizes;

float penumbra_size_at(ivec2 px) {
  vec4 pos = texelFetch(g_position, px, 0);
  vec3 nw = texelFetch(g_normal, px, 0).xyz;
  vec3 fw = texelFetch(g_facet, px, 0).xyz;
  if (!(light.s_min > 0.0 && pos.w > 0.0 && light.shadowed > 0.0) || !map_owns(pos.xyz) || !map_covers(pos.xyz))
    return INF;
  Receiver r = with_facet(receiver_at(pos.xyz, nw), nw, fw);
  if (!in_front(r)) return INF;
  vec2 h;
  int level;
  if (classify(r, h, level) != 2 || !(abs(light_measure(without_facet(r), int(light.integral))) > 1e-12))
    return INF;
  float w = 2.0 * max(h.x, h.y);
  return receiver_penumbra_size(r, pos.xyz, nw, h, occluder_depth(r, w, kernel_threshold()).x);
}

void main() {
  ivec2 px = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(px, ivec2(frame.size.xy)))) return;
  imageStore(sizes, px, vec4(penumbra_size_at(px)));
}
