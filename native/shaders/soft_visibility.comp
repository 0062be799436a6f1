// Soft-shadow visibility pass: ASSM_METHOD is SSM, GBP06 or PCSS.
//
// SSM and GBP06 walk the whole kernel, which can take more loop iterations
// than Mesa llvmpipe allows one invocation (65535 over all loops). They keep
// a per-pixel state (accumulated measure, cursor, done flag), stop after
// u_budget iterations and are dispatched again until no pixel is left
// (counted in `unfinished`). Pass 0 classifies and initialises.
#include "common.glsl"
#include "soft_visibility.glsl"

layout(local_size_x = ASSM_COMPUTE_GROUP, local_size_y = ASSM_COMPUTE_GROUP) in;
layout(binding = 0) uniform sampler2D g_position;
layout(binding = 1) uniform sampler2D g_normal;
layout(r32f, binding = 0) uniform image2D v_buffer;
layout(rgba32f, binding = 1) uniform image2D state;  // x measure, y cursor, z done
layout(rgba32f, binding = 2) uniform writeonly image2D debug_out;  // class, 0, kernel width, computed
layout(std430, binding = 5) buffer Unfinished { uint unfinished; };
uniform int u_pass;
uniform int u_budget;
// ADAPTIVE runs two resumable stages: 0 at level floor(lambda), 1 at the
// neighbouring level where section 5.1 blends, mixing into the v-buffer.
uniform int u_stage;

// Sets the R_* receiver globals from a world-space point and normal for the
// light's shadow map; false when the point is not in front of the light.
bool set_receiver(vec3 world, vec3 normal) {
  R_p = (light.shadow_view * vec4(world, 1.0)).xyz;
  R_n = normalize(mat3(light.shadow_view) * normal);
  R_res0 = R_res = light.soft_params.z;
  R_tan = light.soft.w;
  R_bias0 = R_bias = light.soft_params.w * 2.0 * R_tan * (-R_p.z) / R_res;
  return -R_p.z > 0.0;
}

void finish(ivec2 px, float v) {
  imageStore(v_buffer, px, vec4(v));
  imageStore(state, px, vec4(0.0, 0.0, 1.0, 0.0));
}

void finish_keep(ivec2 px) { imageStore(state, px, vec4(0.0, 0.0, 1.0, 0.0)); }

void main() {
  ivec2 px = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(px, ivec2(frame.size.xy)))) return;
  vec4 st = vec4(0.0);
  if (u_pass > 0) {
    st = imageLoad(state, px);
    if (st.z > 0.0) return;
  }
  vec4 pos = texelFetch(g_position, px, 0);
  if (!(pos.w > 0.0 && light.shadow.x > 0.0 && set_receiver(pos.xyz, texelFetch(g_normal, px, 0).xyz))) {
    if (u_stage == 1) {
      finish_keep(px);
      return;
    }
    if (u_pass == 0) imageStore(debug_out, px, vec4(0.0));
    finish(px, 1.0);
    return;
  }
  int integral = int(light.soft_params.y);
#if ASSM_METHOD == ASSM_METHOD_PCSS
  if (u_pass == 0) imageStore(debug_out, px, vec4(2.0, 0.0, 0.0, 1.0));
  finish(px, pcss_visibility());
#else
  vec2 h;
  int level;
  int cls = classify(h, level);
  float lambda = 0.0;
#if ASSM_METHOD == ASSM_METHOD_ADAPTIVE
  if (cls == 2) lambda = continuous_level(2.0 * max(h.x, h.y), light.adaptive.x);
  int la, lb;
  float wb;
  blend_levels(lambda, light.adaptive.y, la, lb, wb);
  if (u_stage == 1 && (cls != 2 || lb < 0)) {
    finish_keep(px);
    return;
  }
#endif
  // Debug pass: the classification, the continuous level, the kernel width
  // of eq. (1) after the refinement (level-0 texels), whether it is computed.
  if (u_pass == 0 && u_stage == 0)
    imageStore(debug_out, px, vec4(float(cls), lambda, 2.0 * max(h.x, h.y), cls == 2 ? 1.0 : 0.0));
  if (cls != 2) {
    finish(px, cls == 1 ? 0.0 : 1.0);
    return;
  }
  float full = light_measure(integral);
  if (!(abs(full) > 1e-12)) {  // the light is below the horizon: nothing to shadow
    finish(px, 1.0);
    return;
  }
  float measure = st.x;
  int cursor = int(st.y);
#if ASSM_METHOD == ASSM_METHOD_SSM || ASSM_METHOD == ASSM_METHOD_ADAPTIVE
  float t = light.soft_params.x;
#if ASSM_METHOD == ASSM_METHOD_ADAPTIVE
  // Coarse levels use the HSM's min depth with contours shrunk by t = 1.
  int level_here = u_stage == 0 ? la : lb;
  set_level(level_here);
  h /= exp2(float(level_here));
  if (level_here > 0) t = 1.0;
#endif
  if (u_pass == 0) measure = light_centre_occluded(t) ? 0.0 : full;
  bool done = ssm_resume(h, t, integral, measure, cursor, u_budget);
  float v = measure / full;
  if (done) v = reconcile_centre(v, light_centre_occluded(t));
#if ASSM_METHOD == ASSM_METHOD_ADAPTIVE
  if (done && u_stage == 1) v = mix(imageLoad(v_buffer, px).r, clamp(v, 0.0, 1.0), wb);
#endif
#else
  bool done = gbp06_resume(h, integral, measure, cursor, u_budget);
  float v = 1.0 - measure / full;
#endif
  if (done) {
    finish(px, clamp(v, 0.0, 1.0));
  } else {
    imageStore(state, px, vec4(measure, float(cursor), 0.0, 0.0));
    atomicAdd(unfinished, 1u);
  }
#endif
}
