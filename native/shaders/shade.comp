// Accumulates one light's shaded contribution: Lambert diffuse, albedo / pi
// times the light's irradiance times its visibility factor from the v-buffer.
// `weights` accumulates (visibility x irradiance, irradiance) luminances so
// that the Visibility pass is the Cycles ratio shadowed / unshadowed.
#include "common.glsl"
#include "lighting.glsl"

layout(local_size_x = ASSM_COMPUTE_GROUP, local_size_y = ASSM_COMPUTE_GROUP) in;
layout(binding = ASSM_TEX_POSITION) uniform sampler2D g_position;
layout(binding = ASSM_TEX_NORMAL) uniform sampler2D g_normal;
layout(binding = ASSM_TEX_ALBEDO) uniform sampler2D g_albedo;
layout(binding = ASSM_TEX_V_BUFFER) uniform sampler2D v_buffer;
layout(rgba32f, binding = ASSM_IMG_RADIANCE) uniform image2D radiance;
layout(rg32f, binding = ASSM_IMG_SHADE_WEIGHTS) uniform image2D weights;

void main() {
  ivec2 px = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(px, ivec2(frame.size.xy)))) return;
  vec4 pos = texelFetch(g_position, px, 0);
  if (pos.w <= 0.0) return;
  vec3 n = texelFetch(g_normal, px, 0).xyz;
  vec3 albedo = texelFetch(g_albedo, px, 0).rgb;
  float v = texelFetch(v_buffer, px, 0).r;
  vec3 e = unshadowed_irradiance(light, pos.xyz, n);
  vec4 acc = imageLoad(radiance, px);
  imageStore(radiance, px, vec4(acc.rgb + albedo / PI * e * v, 1.0));
  float y = dot(e, vec3(0.2126, 0.7152, 0.0722));
  vec2 w = imageLoad(weights, px).xy;
  imageStore(weights, px, vec4(w + vec2(v * y, y), 0.0, 0.0));
}
