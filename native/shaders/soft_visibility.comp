// Soft-shadow visibility over the pixels that penumbra_selection.comp
// selected (section 6's third pass, with an indirect dispatch): u_mode 0
// runs over the packed pixel list, u_mode 1 over the dense blocks whole;
// each result is scattered to its own pixel of the v-buffer.
// ASSM_METHOD is SSM, GBP06, PCSS or ADAPTIVE.
//
// SSM and GBP06 walk the whole kernel, which can take more loop iterations
// than Mesa llvmpipe allows one invocation (65535 over all loops). They keep
// a per-pixel state (accumulated measure, cursor, done flag), stop after
// u_budget iterations and are dispatched again until no pixel is left
// (counted in `unfinished`). Pass 0 initialises.
#include "common.glsl"
#include "soft_visibility.glsl"
#include "penumbra_list.glsl"

layout(local_size_x = ASSM_LIST_GROUP) in;
layout(binding = ASSM_TEX_POSITION) uniform sampler2D g_position;
layout(binding = ASSM_TEX_NORMAL) uniform sampler2D g_normal;
layout(binding = ASSM_TEX_FACET) uniform sampler2D g_facet;
layout(r32f, binding = ASSM_IMG_V_BUFFER) uniform image2D v_buffer;
layout(rgba32f, binding = ASSM_IMG_STATE) uniform image2D state;  // x measure, y cursor, z done, w selected
layout(rgba32f, binding = ASSM_IMG_DEBUG) uniform readonly image2D selection_debug;  // class, lambda, kernel, computed
layout(rgba32f, binding = ASSM_IMG_SAMPLE) uniform readonly image2D sample_at;  // xyz where to evaluate
layout(rg32f, binding = ASSM_IMG_KERNEL) uniform readonly image2D kernels;      // eq. (1)'s half size there
layout(std430, binding = ASSM_SSBO_UNFINISHED) buffer Counters {
  uint unfinished;    // pixels that need another dispatch
  uint blend_pixels;  // ADAPTIVE: pixels that stage 1 blends
};
uniform int u_mode;
uniform int u_pass;
uniform int u_budget;
// ADAPTIVE runs two resumable stages: 0 at level floor(lambda), 1 at the
// neighbouring level where section 5.1 blends, mixing into the v-buffer.
uniform int u_stage;

void finish(ivec2 px, float v) {
  imageStore(v_buffer, px, vec4(v));
  imageStore(state, px, vec4(0.0, 0.0, 1.0, 1.0));
}

bool list_pixel(out ivec2 px) {
  if (u_mode == 0) {
    if (gl_GlobalInvocationID.x >= list.pixel_dispatch.w) return false;
    px = unpack_xy(pixels[gl_GlobalInvocationID.x]);
    return true;
  }
  uint i = gl_LocalInvocationIndex;
  px = unpack_xy(blocks[gl_WorkGroupID.x]) * ASSM_BLOCK + ivec2(int(i) % ASSM_BLOCK, int(i) / ASSM_BLOCK);
  return all(lessThan(px, ivec2(frame.size.xy)));
}

void main() {
  ivec2 px;
  if (!list_pixel(px)) return;
  vec4 st = imageLoad(state, px);
  if (st.w == 0.0 || (u_pass > 0 && st.z > 0.0)) return;  // not selected, or done
#if ASSM_METHOD == ASSM_METHOD_ADAPTIVE
  // Stage 0 left the neighbouring level lb in state.y (-1: no blending here).
  if (u_stage == 1 && u_pass == 0 && st.y < 0.0) return;
#endif
  vec3 nw = texelFetch(g_normal, px, 0).xyz;
  Receiver r = with_facet(receiver_at(imageLoad(sample_at, px).xyz, nw), nw, texelFetch(g_facet, px, 0).xyz);
  int integral = int(light.integral);
#if ASSM_METHOD == ASSM_METHOD_PCSS
  finish(px, pcss_visibility(r) * facet_visibility(r, integral));
#else
  vec2 h = imageLoad(kernels, px).xy;  // as the selection classified r
#if ASSM_METHOD == ASSM_METHOD_ADAPTIVE
  float lambda = imageLoad(selection_debug, px).y;  // eq. (3), as the selection computed it
  int la, lb;
  float wb;
  blend_levels(lambda, light.blend_width, la, lb, wb);
#endif
  float full = light_measure(r, integral);
  // The share of the unshadowed measure that `full` is (below 1 where the
  // facet's plane clips the light: core/soft_visibility.cpp).
  float whole = r.facet_clips ? light_measure(without_facet(r), integral) : full;
  if (!(abs(full) > 1e-12)) {  // the light is behind the facet
    finish(px, 0.0);
    return;
  }
  float share = full / whole;
  float measure = st.x;
  int cursor = u_pass == 0 ? 0 : int(st.y);
#if ASSM_METHOD == ASSM_METHOD_SSM || ASSM_METHOD == ASSM_METHOD_ADAPTIVE
  float t = light.contour_t;
  Receiver rl = r;  // at the level the walk reads
#if ASSM_METHOD == ASSM_METHOD_ADAPTIVE
  // Coarse levels use the HSM's min depth with contours shrunk by t = 1.
  int level_here = u_stage == 0 ? la : lb;
  rl = at_level(r, level_here);
  h /= exp2(float(level_here));
  if (level_here > 0) t = 1.0;
#endif
  if (u_pass == 0) measure = light_centre_occluded(rl, t) ? 0.0 : full;
  bool done = ssm_resume(rl, h, t, integral, measure, cursor, u_budget);
  float v = measure / full;
  if (done) v = clamp(reconcile_centre(v, light_centre_occluded(rl, t)), 0.0, 1.0) * share;
#if ASSM_METHOD == ASSM_METHOD_ADAPTIVE
  if (done && u_stage == 1) v = mix(imageLoad(v_buffer, px).r, v, wb);
#endif
#else
  bool done = gbp06_resume(r, h, integral, measure, cursor, u_budget);
  float v = clamp(1.0 - measure / full, 0.0, 1.0) * share;
#endif
  if (done) {
    finish(px, clamp(v, 0.0, 1.0));
#if ASSM_METHOD == ASSM_METHOD_ADAPTIVE
    if (u_stage == 0) {
      imageStore(state, px, vec4(0.0, float(lb), 1.0, 1.0));
      if (lb >= 0) atomicAdd(blend_pixels, 1u);
    }
#endif
  } else {
    imageStore(state, px, vec4(measure, float(cursor), 0.0, 1.0));
    atomicAdd(unfinished, 1u);
  }
#endif
}
