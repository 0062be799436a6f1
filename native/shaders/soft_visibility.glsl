// Soft-shadow visibility of one receiver from one shadow map and its HSM:
// the paper's sections 3 and 4 (SSM) and the baselines GBP06 and PCSS. Every
// function takes the Receiver (receiver.glsl) it works for. The CPU
// reference of every function here is native/core/soft_visibility.cpp and
// native/core/radial_integration.cpp; keep them in step.
#include "contour_table.h"
#include "lighting.glsl"

#define ASSM_RULE(n, ax, axt, ay, ayt, ha, bx, bxt, by, byt, hb) n, ax, axt, ay, ayt, ha, bx, bxt, by, byt, hb,
const int CONTOUR[16 * ASSM_RULE_SIZE + 1] = int[](ASSM_CONTOUR_RULES 0);
#undef ASSM_RULE

#define MAXC 26       // clipped polygon vertices: 3 + 16 light corners, + horizon
const float INF = 1.0 / 0.0;

// Loop iterations spent by this invocation. Mesa llvmpipe stops every loop
// of an invocation after 65535 iterations in all (LP_MAX_TGSI_LOOP_ITERATIONS,
// shared by all loops), so the passes count their work and resume in a next
// dispatch instead of running past it (see soft_visibility.comp).
int g_iter = 0;

layout(binding = ASSM_TEX_SHADOW_MAP) uniform sampler2D shadow_map;  // R32F linear depth z_s
layout(binding = ASSM_TEX_HSM) uniform sampler2D hsm;         // RG32F (min, max) mip chain

#include "receiver.glsl"
#include "light_polygon.glsl"
#include "round_light.glsl"

// --- the receiver's facet (Receiver::facet in core/soft_visibility.h) -------
// Light below the plane of the triangle p lies on reaches the triangle's
// back: where the facet differs from the shading normal (smooth shading)
// and the light reaches below its plane, polygon_measure clips to it.
// Only that measure clips, so only with it does the facet decide what
// occludes (above_planes).
Receiver with_facet(Receiver r, vec3 normal, vec3 facet) {
  if (facet == normal || facet == vec3(0.0) || int(light.integral) != ASSM_INTEGRAL_WEIGHTED) return r;
  r.fl = normalize(mat3(light.shadow_view) * facet);
  r.has_facet = true;
  vec3 f = r.M * r.fl;
  float h = dot(f, r.pp);
  bool above = true;
  if (light_round()) {
    vec2 ab = light_axes();
    above = -length(vec2(f.x * ab.x, f.y * ab.y)) - h > 0.0;
  } else {
    for (int i = 0; i < light_count(); ++i) above = above && f.x * light_vertex(i).x + f.y * light_vertex(i).y - h > 0.0;
  }
  r.fp = f;
  r.facet_clips = !above;
  return r;
}

Receiver without_facet(Receiver r) {
  r.facet_clips = false;
  return r;
}

float light_measure(Receiver r, int integral);

// The visibility of a receiver no sample occludes: the share of the light's
// irradiance above the facet's plane.
float facet_visibility(Receiver r, int integral) {
  if (!r.facet_clips) return 1.0;
  float all = light_measure(without_facet(r), integral);
  return abs(all) > 1e-12 ? clamp(light_measure(r, integral) / all, 0.0, 1.0) : 1.0;
}

// --- the light's measure and one edge's radial integral (section 4.2) -------
float light_measure(Receiver r, int integral) {
  if (light_round()) return round_light_measure(r, integral);
  Polygon P;
  P.n = light_count();
  for (int i = 0; i < P.n; ++i) P.v[i] = light_vertex(i);
  return polygon_measure(r, P, integral);
}

float border_distance(vec2 d, out int edge) {
  float best = INF;
  edge = 0;
  int n = light_count();
  g_iter += n;
  for (int i = 0; i < n; ++i) {
    vec2 p = light_vertex(i), e = light_vertex((i + 1) % n) - p;
    float denom = cross2(d, e);
    if (abs(denom) < 1e-30) continue;
    float s = cross2(p, e) / denom, u = cross2(p, d) / denom;
    if (s > 0.0 && u >= -1e-6 && u <= 1.0 + 1e-6 && s < best) {
      best = s;
      edge = i;
    }
  }
  return best;
}

// True when the segment a-b misses the convex light (separating axes: the
// light's edges and the segment's own line). Such an edge adds exactly 0.
bool segment_misses_light(vec2 a, vec2 b) {
  int n = light_count();
  g_iter += 2 * n;
  for (int i = 0; i < n; ++i) {
    vec2 p = light_vertex(i), e = light_vertex((i + 1) % n) - p;
    if (cross2(e, a - p) < 0.0 && cross2(e, b - p) < 0.0) return true;
  }
  vec2 d = b - a;
  bool left = false, right = false;
  for (int i = 0; i < n; ++i) {
    float c = cross2(d, light_vertex(i) - a);
    left = left || c > 0.0;
    right = right || c < 0.0;
  }
  return !(left && right);
}

// measure(T) - measure(W) for the back-projected edge a -> b (occluder on
// its right): see core/radial_integration.h.
float edge_contribution(Receiver r, vec2 a, vec2 b, int integral) {
  if (light_round()) return round_edge_contribution(r, a, b, integral);
  float la = length(a), lb = length(b);
  if (la < 1e-20 || lb < 1e-20 || abs(cross2(a, b)) < 1e-12 * la * lb) return 0.0;
  if (segment_misses_light(a, b)) return 0.0;
  Polygon T;
  T.n = 3;
  T.v[0] = vec2(0.0);
  T.v[1] = a;
  T.v[2] = b;
  clip_to_light(T);
  float t = polygon_measure(r, T, integral);
  vec2 da = a / la, db = b / lb;
  float sweep = cross2(da, db);
  int ea, eb;
  float ra = border_distance(da, ea), rb = border_distance(db, eb);
  int n = light_count();
  Polygon W;
  W.n = 0;
  W.v[W.n++] = vec2(0.0);
  W.v[W.n++] = ra * da;
  g_iter += n;
  if (ea != eb) {
    if (sweep > 0.0) {
      for (int k = (ea + 1) % n, s = 0; s < n; k = (k + 1) % n, ++s) {
        W.v[W.n++] = light_vertex(k);
        if (k == eb) break;
      }
    } else {
      for (int k = ea, s = 0; s < n; k = (k + n - 1) % n, ++s) {
        W.v[W.n++] = light_vertex(k);
        if (k == (eb + 1) % n) break;
      }
    }
  }
  W.v[W.n++] = rb * db;
  return t - polygon_measure(r, W, integral);
}

uint block_mask(Receiver r, ivec2 t) {
  return uint(occluded(r, t)) | uint(occluded(r, t + ivec2(1, 0))) << 1 |
         uint(occluded(r, t + ivec2(1, 1))) << 2 | uint(occluded(r, t + ivec2(0, 1))) << 3;
}

// --- section 3: kernel (eq. 1), refinement, classification -------------------
vec2 kernel_half(Receiver r, float z_min) {
  float zp = -r.p.z;
  return vec2(light.half_x, light.half_y) * r.kscale * (depth_term(r, z_min) - depth_term(r, zp)) * r.res / (2.0 * r.tan);
}

// Texels outside the map are (+inf, +inf): only the range inside is read,
// so a kernel far wider than the map (an occluder almost at the light)
// costs no more than the whole level.
vec2 level_bounds(Receiver r, int l, vec2 c, vec2 h) {
  float s = exp2(float(l));
  int n = hsm_size(r, l);
  ivec2 lo = ivec2(clamp(floor((c - h) / s), -1.0, float(n))), hi = ivec2(clamp(floor((c + h) / s), -1.0, float(n)));
  vec2 b = vec2(INF, -INF);
  if (any(lessThan(lo, ivec2(0))) || any(greaterThanEqual(hi, ivec2(n)))) b.y = INF;
  lo = max(lo, ivec2(0));
  hi = min(hi, ivec2(n - 1));
  for (int j = lo.y; j <= hi.y; ++j)
    for (int i = lo.x; i <= hi.x; ++i) {
      ++g_iter;
      vec2 v = hsm_at(r, l, ivec2(i, j));
      b = vec2(min(b.x, v.x), max(b.y, v.y));
    }
  return b;
}

// Whether every sample of texels [lo, hi] at a depth within [z.x, z.y] is
// above r's planes: n.(s - p) is multilinear in x, y and depth, so the
// box's 8 corners bound it (for the facet's plane too).
bool box_above_plane(Receiver r, vec2 lo, vec2 hi, vec2 z) {
  for (int k = 0; k < 8; ++k) {
    vec2 uv = vec2((k & 1) != 0 ? hi.x : lo.x, (k & 2) != 0 ? hi.y : lo.y) + 0.5;
    if (!above_planes(r, sample_position(r, uv, (k & 4) != 0 ? z.y : z.x))) return false;
  }
  return true;
}

// Whether no sample of texels [lo, hi] at a depth within [z.x, z.y] is
// above r's tangent plane, or none above its facet's (core/
// occlusion_test.h box_below): then none occludes.
bool box_below_plane(Receiver r, vec2 lo, vec2 hi, vec2 z) {
  bool tangent_below = true, facet_below = r.has_facet;
  for (int k = 0; k < 8; ++k) {
    vec2 uv = vec2((k & 1) != 0 ? hi.x : lo.x, (k & 2) != 0 ? hi.y : lo.y) + 0.5;
    vec3 d = sample_position(r, uv, (k & 4) != 0 ? z.y : z.x) - r.p;
    tangent_below = tangent_below && !(dot(r.n, d) > r.bias);
    facet_below = facet_below && !(dot(r.fl, d) > r.bias);
  }
  return tangent_below || facet_below;
}

// The texels the walk reads for the kernel of half size h around c.
void kernel_box(Receiver r, vec2 c, vec2 h, out vec2 lo, out vec2 hi) {
  lo = clamp(ceil(c - h - 1.5), -1.0, r.res);
  hi = clamp(floor(c + h - 0.5), -2.0, r.res - 1.0) + 1.0;
}

// Whether every sample that the walk reads for the kernel of half size h
// around c lies above r's tangent plane, their depths within [z.x, z.y]
// (core/soft_visibility.cpp's kernel_above_plane), or none does
// (kernel_below_plane).
bool kernel_above_plane(Receiver r, vec2 c, vec2 h, vec2 z) {
  vec2 lo, hi;
  kernel_box(r, c, h, lo, hi);
  return box_above_plane(r, lo, hi, z);
}
bool kernel_below_plane(Receiver r, vec2 c, vec2 h, vec2 z) {
  vec2 lo, hi;
  kernel_box(r, c, h, lo, hi);
  return box_below_plane(r, lo, hi, z);
}

// Returns ASSM class 0 lit, 1 umbra, 2 penumbra; `h` the final kernel half
// size in texels, `level` the HSM level of the last refinement.
int classify(Receiver r, out vec2 h, out int level) {
  float zp = -r.p.z;
  float z_min = hsm_at(r, hsm_top(), ivec2(0)).x;
  h = vec2(0.0);
  level = 0;
  if (!(z_min < zp - r.bias)) return 0;
  vec2 c = image_coords(r, r.p);
  vec2 b = vec2(z_min, INF);
  for (int it = 0; it < ASSM_KERNEL_REFINEMENTS; ++it) {
    h = kernel_half(r, z_min);
    float w = 2.0 * max(h.x, h.y);
    level = clamp(int(floor(log2(max(w, 1.0)))), 0, hsm_top());
    b = level_bounds(r, level, c, h);
    if (!(b.x < zp - r.bias)) return 0;
    if (!(b.x > z_min)) break;
    z_min = b.x;
  }
  h = kernel_half(r, z_min);
  // Lit too where the kernel's samples closer than p all lie below p's
  // planes: the walk would find no occluder (core/soft_visibility.cpp).
  if (kernel_below_plane(r, c, h, vec2(b.x, min(b.y, zp - r.bias)))) return 0;
  // Umbra needs every sample to occlude: the HSM sees depths only, so the
  // kernel's samples must pass the tangent-plane test too (a receiver
  // sloped away from the light has the samples of its own surface closer
  // than p; see core/soft_visibility.cpp's classify).
  return b.y < zp - r.bias && kernel_above_plane(r, c, h, b) ? 1 : 2;
}

ivec2 holder_texel(ivec2 t, int k) { return t + ivec2((k == 1 || k == 2) ? 1 : 0, k >= 2 ? 1 : 0); }

// True when the tile of 8x8 blocks at `t0` has no occluder (HSM level 3).
bool tile_is_empty(Receiver r, ivec2 t0) {
  int l = min(r.level + 3, hsm_top());
  ivec2 lo = t0 >> (l - r.level), hi = (t0 + 8) >> (l - r.level);
  float m = INF;
  g_iter += 4;
  for (int j = lo.y; j <= hi.y; ++j)
    for (int i = lo.x; i <= hi.x; ++i) m = min(m, hsm_at(r, l, ivec2(i, j)).x);
  return !(m < -r.p.z - r.bias);
}

// True when every sample of the tile occludes (so its blocks have mask 0xF
// and no contour edge): all depths closer than p (HSM level 3 max) and the
// tangent-plane test passed at the 8 corners of the tile's (x, y, depth)
// box, which bound n.(s - p) since it is multilinear in x, y and z.
bool tile_is_full(Receiver r, ivec2 t0) {
  int l = min(r.level + 3, hsm_top());
  ivec2 lo = t0 >> (l - r.level), hi = (t0 + 8) >> (l - r.level);
  vec2 b = vec2(INF, -INF);
  g_iter += 12;
  for (int j = lo.y; j <= hi.y; ++j)
    for (int i = lo.x; i <= hi.x; ++i) {
      vec2 v = hsm_at(r, l, ivec2(i, j));
      b = vec2(min(b.x, v.x), max(b.y, v.y));
    }
  return b.y < -r.p.z - r.bias && box_above_plane(r, vec2(t0), vec2(t0 + 8), b);
}

#include "contour_walk.glsl"
#include "light_levels.glsl"
#include "baselines.glsl"
