// Hard shadows: one shadow-map test from the light centre (paper section 3,
// before any soft-shadow computation) with a slope-scaled bias and a
// normal offset; none where the centre is behind the receiver's facet.
#include "common.glsl"
#include "lighting.glsl"

layout(local_size_x = ASSM_COMPUTE_GROUP, local_size_y = ASSM_COMPUTE_GROUP) in;
layout(binding = ASSM_TEX_POSITION) uniform sampler2D g_position;
layout(binding = ASSM_TEX_NORMAL) uniform sampler2D g_normal;
layout(binding = ASSM_TEX_FACET) uniform sampler2D g_facet;
layout(binding = ASSM_TEX_SHADOW_MAP) uniform sampler2D shadow_map;
layout(r32f, binding = ASSM_IMG_V_BUFFER) uniform writeonly image2D v_buffer;

void main() {
  ivec2 px = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(px, ivec2(frame.size.xy)))) return;
  vec4 pos = texelFetch(g_position, px, 0);
  if (pos.w > 0.0 && !map_owns(pos.xyz)) return;  // another cube face's receiver
  float v = 1.0;
  if (pos.w > 0.0 && light.shadowed > 0.0) {
    vec3 n = texelFetch(g_normal, px, 0).xyz;
    vec3 to_light = light.orthographic > 0.0 ? -light.direction_shape.xyz
                                        : normalize(light.position_type.xyz - pos.xyz);
    float cos_t = clamp(abs(dot(n, to_light)), 0.05, 1.0);
    float tan_t = sqrt(1.0 - cos_t * cos_t) / cos_t;
    float z_p0 = -(light.shadow_view * vec4(pos.xyz, 1.0)).z;
    float texel = light.orthographic > 0.0 ? light.texel_scale : light.texel_scale * z_p0;
    // Normal offset (the lookup moves off the surface by about a texel where
    // the light grazes it) plus a slope-scaled depth bias: one texel's depth
    // footprint grown with tan(theta), so lit surfaces do not shadow themselves.
    vec3 q = pos.xyz + n * (light.slope_bias * texel * sqrt(1.0 - cos_t * cos_t));
    vec4 clip = light.shadow_view_proj * vec4(q, 1.0);
    vec3 ndc = clip.xyz / clip.w;
    float z_p = -(light.shadow_view * vec4(q, 1.0)).z;
    vec3 f = texelFetch(g_facet, px, 0).xyz;
    if (!map_covers(pos.xyz)) {
      v = uncovered_visibility(pos.xyz, n);
    } else if (f != n && f != vec3(0.0) && !(dot(f, to_light) > 0.0)) {
      v = 0.0;  // the light centre is behind the facet's plane (Receiver::facet)
    } else if (clip.w > 0.0) {  // the offset point may leave the map by a texel: clamped
      vec2 uv = ndc.xy * 0.5 + 0.5;
      ivec2 size = textureSize(shadow_map, 0);
      float z_s = texelFetch(shadow_map, clamp(ivec2(uv * vec2(size)), ivec2(0), size - 1), 0).r;
      float bias = light.slope_bias * texel * (1.0 + min(tan_t, 10.0));
      v = z_s < z_p - bias ? 0.0 : 1.0;
    }
  }
  imageStore(v_buffer, px, vec4(v));
}
