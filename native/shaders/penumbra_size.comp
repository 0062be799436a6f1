// ADAPTIVE's classification (section 3) and lambda (section 5.1) of every
// receiver, and section 5.2's eq. (4) and (5) at every penumbra pixel, +inf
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
layout(rgba32f, binding = ASSM_IMG_PENUMBRA_ESTIMATE) uniform writeonly image2D estimate;  // class, h, lambda

// Writes the receiver's class (section 3), kernel half size (eq. 1) and
// lambda (eq. 3) to `estimate` for the selection, which reads them instead
// of classifying again; returns s_scr.
float penumbra_size_at(ivec2 px) {
  vec4 pos = texelFetch(g_position, px, 0);
  vec3 nw = texelFetch(g_normal, px, 0).xyz;
  vec3 fw = texelFetch(g_facet, px, 0).xyz;
  // The selection classifies no other pixel (penumbra_selection.comp's select_pixel).
  if (!(pos.w > 0.0 && light.shadowed > 0.0) || !map_owns(pos.xyz) || !map_covers(pos.xyz)) return INF;
  Receiver r = with_facet(receiver_at(pos.xyz, nw), nw, fw);
  if (!in_front(r)) return INF;
  vec2 h;
  int level;
  int cls = classify(r, h, level);
  float w = 2.0 * max(h.x, h.y), lambda = 0.0;
  vec2 occ = vec2(0.0);
  bool penumbra = cls == 2 && abs(light_measure(without_facet(r), int(light.integral))) > 1e-12;
  if (penumbra) {
    occ = occluder_depth(r, w, kernel_threshold());
    lambda = continuous_level(r, w, kernel_threshold(), occ);
  }
  imageStore(estimate, px, vec4(float(cls), h, lambda));
  if (!penumbra || !(light.s_min > 0.0)) return INF;
  return receiver_penumbra_size(r, pos.xyz, nw, h, occ.x);
}

void main() {
  ivec2 px = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(px, ivec2(frame.size.xy)))) return;
  imageStore(sizes, px, vec4(penumbra_size_at(px)));
}
