// REFERENCE: ground truth from many hard shadow maps, one per stratified
// point on the light (the paper's figure 1 uses 1024). Each dispatch adds one
// light sample: (weight x visible, weight) per pixel; the weight is the
// sample's irradiance term cos_r cos_l / d^2 for the weighted integral and 1
// for the plain one. With ASSM_RESOLVE it writes num / den to the v-buffer.
#include "common.glsl"
#include "lighting.glsl"
#include "soft_visibility.glsl"

layout(local_size_x = ASSM_COMPUTE_GROUP, local_size_y = ASSM_COMPUTE_GROUP) in;
layout(binding = ASSM_TEX_POSITION) uniform sampler2D g_position;
layout(binding = ASSM_TEX_NORMAL) uniform sampler2D g_normal;
layout(binding = ASSM_TEX_FACET) uniform sampler2D g_facet;
layout(rg32f, binding = ASSM_IMG_REFERENCE_SUMS) uniform image2D accum;
layout(r32f, binding = ASSM_IMG_V_BUFFER) uniform writeonly image2D v_buffer;

void main() {
  ivec2 px = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(px, ivec2(frame.size.xy)))) return;
#ifdef ASSM_RESOLVE
  vec2 a = imageLoad(accum, px).xy;
  imageStore(v_buffer, px, vec4(a.y > 0.0 ? clamp(a.x / a.y, 0.0, 1.0) : 1.0));
#else
  vec4 pos = texelFetch(g_position, px, 0);
  if (pos.w <= 0.0 || !map_owns(pos.xyz)) return;  // the other map of a centre and its rim
  vec3 n = texelFetch(g_normal, px, 0).xyz;
  // The sample point is this light's centre (its shadow map's origin).
  vec3 to_light = light.position_type.xyz - pos.xyz;
  float d2 = dot(to_light, to_light);
  vec3 l = to_light * inversesqrt(max(d2, 1e-20));
  float w = 1.0;
  if (int(light.integral) == ASSM_INTEGRAL_WEIGHTED)
    w = max(dot(n, l), 0.0) * max(dot(-l, light.direction_shape.xyz), 0.0) / max(d2, 1e-20);
  float visible = 1.0;
  if (int(light.integral) == ASSM_INTEGRAL_WEIGHTED && !(dot(texelFetch(g_facet, px, 0).xyz, to_light) > 0.0)) {
    visible = 0.0;  // behind the facet's plane: it lights the triangle's back (Receiver::facet)
  } else if (!map_covers(pos.xyz)) {
    visible = 0.0;  // never counted lit unseen (lighting.glsl uncovered_visibility)
  } else {
    Receiver r = with_facet(receiver_at(pos.xyz, n), n, texelFetch(g_facet, px, 0).xyz);
    vec2 uv = image_coords(r, r.p);
    if (in_front(r) && all(greaterThanEqual(uv, vec2(0.0))) && all(lessThan(uv, vec2(r.res)))) {
      // The texel p projects to is often the mesh's own next facet, above
      // the tangent plane but below the facet's: occluded() leaves it out,
      // as it can hide no light that reaches p.
      visible = occluded(r, ivec2(floor(uv))) ? 0.0 : 1.0;
    }
  }
  vec2 a = imageLoad(accum, px).xy;
  imageStore(accum, px, vec4(a + vec2(w * visible, w), 0.0, 0.0));
#endif
}
