// Section 6's first two passes (after penumbra_size.comp for ADAPTIVE), one
// work group per screen block of ASSM_BLOCK^2 pixels: classify every pixel
// (section 3; ADAPTIVE reads penumbra_size.comp's class), apply the
// view-dependent selection (section 5.2, eq. 4-6, full sampling on the
// discontinuity buffer), write the exact v-buffer
// value of lit and umbra pixels, then pack the selected penumbra pixels: a
// block with at least ASSM_DENSE_BLOCK_PIXELS of them is listed whole, the
// others append their pixels to one list (one atomic per block, so each
// run stays contiguous), and blocks without any add nothing.
//
// Outputs per pixel: v-buffer (exact values), weight (1 known, 0 a gap for
// the pull-push), state (w 1 when selected for soft_visibility.comp),
// debug (class, lambda, kernel width, computed) and sample (where the
// visibility is evaluated, and the pixel's surface lattice of section 5.2).
#include "common.glsl"
#include "lighting.glsl"
#include "soft_visibility.glsl"
#include "screen_selection.glsl"
#include "penumbra_list.glsl"

layout(local_size_x = ASSM_BLOCK, local_size_y = ASSM_BLOCK) in;
layout(binding = ASSM_TEX_POSITION) uniform sampler2D g_position;
layout(binding = ASSM_TEX_NORMAL) uniform sampler2D g_normal;
layout(binding = ASSM_TEX_FACET) uniform sampler2D g_facet;
layout(binding = ASSM_TEX_DISCONTINUITY) uniform sampler2D discontinuity;  // R8, 1 near a discontinuity
layout(binding = ASSM_TEX_PENUMBRA_SIZE) uniform sampler2D penumbra_sizes;  // R32F, ADAPTIVE: s_scr (eq. 5), windowed
layout(binding = ASSM_TEX_PENUMBRA_ESTIMATE) uniform sampler2D estimates;   // RGBA32F, ADAPTIVE: class, h, lambda
layout(r32f, binding = ASSM_IMG_V_BUFFER) uniform writeonly image2D v_buffer;
layout(rgba32f, binding = ASSM_IMG_STATE) uniform writeonly image2D state;
layout(rgba32f, binding = ASSM_IMG_DEBUG) uniform writeonly image2D debug_out;
layout(r32f, binding = ASSM_IMG_WEIGHT) uniform writeonly image2D weight;
layout(rgba32f, binding = ASSM_IMG_SAMPLE) uniform writeonly image2D sample_out;
layout(rg32f, binding = ASSM_IMG_KERNEL) uniform writeonly image2D kernel_out;  // for soft_visibility.comp

shared uint s_count;
shared uint s_base;
shared uint s_slot;
const uint DENSE = 0xFFFFFFFFu;

// Whether a receiver of another map of this light lies within the pattern
// width h of pixel px: where two maps meet their estimates differ a little,
// and a sparse sampling on one side would show it, so it is a potential
// discontinuity of section 5.2 and fully sampled. A straight border that
// separates px from a point of the square of half-width h separates it
// from one of its corners, so the corners tell.
bool near_another_map(ivec2 px, int h) {
  if (!map_shares_receivers()) return false;
  ivec2 size = ivec2(frame.size.xy);
  for (int k = 0; k < 4; ++k) {
    ivec2 q = clamp(px + h * ivec2((k & 1) != 0 ? 1 : -1, (k & 2) != 0 ? 1 : -1), ivec2(0), size - 1);
    vec4 p = texelFetch(g_position, q, 0);
    if (p.w > 0.0 && !map_owns(p.xyz)) return true;
  }
  return false;
}

// Returns 0 for an exact pixel (v set), 1 for a selected one (`kernel` its
// kernel half size where sample_at evaluates it), 2 for a gap, 3 for a
// pixel another map of this light shades (its buffers untouched).
int select_pixel(ivec2 px, out float v, out vec4 dbg, out vec4 sample_at, out vec2 kernel) {
  v = 1.0;
  dbg = vec4(0.0);
  kernel = vec2(0.0);
  vec4 pos = texelFetch(g_position, px, 0);
  vec3 nw = texelFetch(g_normal, px, 0).xyz;
  vec3 fw = texelFetch(g_facet, px, 0).xyz;
  sample_at = vec4(pos.xyz, float(ASSM_NO_LATTICE));
  if (pos.w > 0.0 && !map_owns(pos.xyz)) return 3;  // another cube face's receiver
  if (pos.w > 0.0 && light.shadowed > 0.0 && !map_covers(pos.xyz)) {
    v = uncovered_visibility(pos.xyz, nw);
    return 0;
  }
  if (!(pos.w > 0.0 && light.shadowed > 0.0)) return 0;
  Receiver r = with_facet(receiver_at(pos.xyz, nw), nw, fw);
  if (!in_front(r)) return 0;
#if ASSM_METHOD == ASSM_METHOD_PCSS
  dbg = vec4(2.0, 0.0, 0.0, 1.0);
  return 1;  // PCSS has no classification: every receiver runs
#else
  vec2 h;
  int level;
#if ASSM_METHOD == ASSM_METHOD_ADAPTIVE
  vec4 estimate = texelFetch(estimates, px, 0);  // penumbra_size.comp classified r
  int cls = int(estimate.x);
  h = estimate.yz;
#else
  int cls = classify(r, h, level);
#endif
  float w = 2.0 * max(h.x, h.y);
  dbg = vec4(float(cls), 0.0, w, 0.0);
  if (cls != 2) {
    v = cls == 1 ? 0.0 : facet_visibility(r, int(light.integral));
    return 0;
  }
  if (!(abs(light_measure(without_facet(r), int(light.integral))) > 1e-12)) return 0;  // light below the horizon
  dbg.w = 1.0;
#if ASSM_METHOD == ASSM_METHOD_ADAPTIVE
  dbg.y = estimate.w;
  float s_min = light.s_min;
  // Eq. (4) and (5) as penumbra_size.comp found them, the smallest around px
  // (penumbra_window.comp).
  float s_scr = texelFetch(penumbra_sizes, px, 0).r;
  if (s_min > 0.0 && texelFetch(discontinuity, px, 0).r == 0.0 && !near_another_map(px, int(light.pattern_size)) &&
      s_scr < INF) {
    vec3 at;
    int k;
    bool computed = select_on_surface(s_scr, s_min, int(light.pattern_size), pos.xyz, normalize(nw), px, at, k);
    sample_at = vec4(pos.xyz, float(k));
    if (!computed) {
      dbg.w = 0.0;
      return 2;
    }
    // A lattice sample: its cell's centre, classified again there.
    Receiver ry = with_facet(receiver_at(at, nw), nw, fw);
    if (at != pos.xyz && map_covers(at) && in_front(ry)) {
      sample_at.xyz = at;
      int cls_y = classify(ry, h, level);
      if (cls_y != 2) {
        v = cls_y == 1 ? 0.0 : facet_visibility(ry, int(light.integral));
        return 0;
      }
      if (!(abs(light_measure(without_facet(ry), int(light.integral))) > 1e-12)) return 0;
      float wy = 2.0 * max(h.x, h.y);
      dbg.y = continuous_level(ry, wy, kernel_threshold(), occluder_depth(ry, wy, kernel_threshold()));
    }
  }
#endif
  kernel = h;
  return 1;
#endif
}

void main() {
  ivec2 px = ivec2(gl_GlobalInvocationID.xy);
  bool inside = all(lessThan(px, ivec2(frame.size.xy)));
  if (gl_LocalInvocationIndex == 0u) {
    s_count = 0u;
    s_slot = 0u;
  }
  barrier();
  int kind = 0;
  if (inside) {
    float v;
    vec4 dbg, sample_at;
    vec2 kernel;
    kind = select_pixel(px, v, dbg, sample_at, kernel);
    if (kind == 0) imageStore(v_buffer, px, vec4(v));
    if (kind == 1) imageStore(kernel_out, px, vec4(kernel, 0.0, 0.0));
    if (kind != 3) {
      imageStore(weight, px, vec4(kind == 2 ? 0.0 : 1.0));
      imageStore(debug_out, px, dbg);
      imageStore(sample_out, px, sample_at);
    }
    imageStore(state, px, vec4(0.0, 0.0, kind == 1 ? 0.0 : 1.0, kind == 1 ? 1.0 : 0.0));
    if (kind == 1) atomicAdd(s_count, 1u);
    if (kind == 2) atomicAdd(list.gaps.x, 1u);
  }
  barrier();
  if (gl_LocalInvocationIndex == 0u) {
    s_base = DENSE;
    if (s_count >= uint(ASSM_DENSE_BLOCK_PIXELS)) {
      blocks[atomicAdd(list.block_dispatch.w, 1u)] = pack_xy(ivec2(gl_WorkGroupID.xy));
    } else if (s_count > 0u) {
      s_base = atomicAdd(list.pixel_dispatch.w, s_count);
    }
  }
  barrier();
  if (kind == 1 && s_base != DENSE) pixels[s_base + atomicAdd(s_slot, 1u)] = pack_xy(px);
}
