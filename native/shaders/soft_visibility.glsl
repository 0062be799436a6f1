// Soft-shadow visibility of one receiver from one shadow map and its HSM:
// the paper's sections 3 and 4 (SSM) and the baselines GBP06 and PCSS. The
// CPU reference of every function here is native/core/soft_visibility.cpp
// and native/core/radial_integration.cpp; keep them in step.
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

// --- the receiver being shaded (light space) --------------------------------
// (Initialised so the compiler sees no use before assignment.)
vec3 R_p = vec3(0.0, 0.0, -1.0);  // position; its depth is z_p = -R_p.z
vec3 R_n = vec3(0.0, 0.0, 1.0);   // unit normal
float R_bias = 0.0;               // metres
float R_res = 1.0;                // shadow-map resolution
float R_tan = 1.0;                // tan of the frustum's half angle (orthographic: half width)
bool R_ortho = false;             // orthographic shadow map (sun)
// The back-projection plane (section 4.2) as a frame in which it is z = 0
// with the light centre at the origin: x_plane = R_M (x - R_o). Identity for
// area lights; see set_receiver().
mat3 R_M = mat3(1.0);
vec3 R_o = vec3(0.0);
vec3 R_pp = vec3(0.0, 0.0, -1.0);  // the receiver in that frame
vec3 R_np = vec3(0.0, 0.0, 1.0);
float R_kscale = 1.0;              // kernel growth for a light plane tilted from the map's
// Section 5.1: the HSM level the contour walk reads (its min depths), and
// the level-0 values that set_level() scales.
int R_level = 0;
float R_res0 = 1.0;
float R_bias0 = 0.0;

// Reads HSM level L as the shadow map: texels of 2^L, the min depth, and a
// depth bias grown with the texel (core/soft_visibility.h receiver_at_level).
void set_level(int level) {
  R_level = level;
  R_res = R_res0 / exp2(float(level));
  R_bias = level > 0 ? R_bias0 * ASSM_LEVEL_BIAS * exp2(float(level)) : R_bias0;
}

// The HSM's texel t at level l. With ASSM_WORKAROUND_CONSTANT_LEVEL_FETCH
// (render/driver_workarounds.h, llvmpipe-texel-fetch-level) each fetch has
// a constant level: llvmpipe reads wrong texels when the level differs
// between neighbouring pixels (ADAPTIVE picks one per pixel).
vec2 hsm_fetch(ivec2 t, int l) {
#ifdef ASSM_WORKAROUND_CONSTANT_LEVEL_FETCH
  switch (l) {
    case 0: return texelFetch(hsm, t, 0).rg;
    case 1: return texelFetch(hsm, t, 1).rg;
    case 2: return texelFetch(hsm, t, 2).rg;
    case 3: return texelFetch(hsm, t, 3).rg;
    case 4: return texelFetch(hsm, t, 4).rg;
    case 5: return texelFetch(hsm, t, 5).rg;
    case 6: return texelFetch(hsm, t, 6).rg;
    case 7: return texelFetch(hsm, t, 7).rg;
    case 8: return texelFetch(hsm, t, 8).rg;
    case 9: return texelFetch(hsm, t, 9).rg;
    case 10: return texelFetch(hsm, t, 10).rg;
    case 11: return texelFetch(hsm, t, 11).rg;
    case 12: return texelFetch(hsm, t, 12).rg;
    case 13: return texelFetch(hsm, t, 13).rg;
    default: return texelFetch(hsm, t, 14).rg;
  }
#else
  return texelFetch(hsm, t, l).rg;
#endif
}

float depth_at(ivec2 t) {
  if (any(lessThan(t, ivec2(0))) || any(greaterThanEqual(t, ivec2(int(R_res))))) return INF;
  // An if, not ?: (which may evaluate both sides): most pixels read level 0.
  if (R_level == 0) return texelFetch(shadow_map, t, 0).r;
  return hsm_fetch(t, R_level).r;
}

vec3 sample_position(vec2 texel_coords, float z) {
  vec2 ndc = texel_coords / R_res * 2.0 - 1.0;
  return vec3(ndc * R_tan * (R_ortho ? 1.0 : z), -z);
}

// Closer to the light than p and above p's tangent plane (see
// core/soft_visibility.h Receiver::occluded_by).
bool occluded(ivec2 t) {
  float z = depth_at(t);
  if (!(z < -R_p.z - R_bias)) return false;
  return dot(R_n, sample_position(vec2(t) + 0.5, z) - R_p) > R_bias;
}

vec2 image_coords(vec3 p) { return (p.xy / (R_tan * (R_ortho ? 1.0 : -p.z)) + 1.0) * 0.5 * R_res; }

// Back-projects the light-space point x (between p and the light) from p
// onto the light plane, in the plane's frame.
vec2 back_project(vec3 x) {
  vec3 y = R_M * (x - R_o);
  float k = -R_pp.z / (y.z - R_pp.z);
  return R_pp.xy + (y.xy - R_pp.xy) * k;
}

// Eq. (1)'s depth term: 1/z for a light at the map's origin, -z for a
// directional one (the penumbra grows as tan * (z_p - z_occ)).
float depth_term(float z) { return R_ortho ? -z : 1.0 / z; }

vec2 hsm_at(int l, ivec2 t) {
  ivec2 n = max(ivec2(int(R_res0)) >> l, ivec2(1));
  if (any(lessThan(t, ivec2(0))) || any(greaterThanEqual(t, n))) return vec2(INF);
  return hsm_fetch(t, l);
}

int hsm_top() { return textureQueryLevels(hsm) - 1; }

// --- light polygon and measures (section 4.2) -------------------------------
int light_count() { return int(light.vertex_count); }
vec2 light_vertex(int k) {
  vec4 v = light.polygon[k >> 1];
  return (k & 1) == 0 ? v.xy : v.zw;
}
float cross2(vec2 u, vec2 v) { return u.x * v.y - u.y * v.x; }

vec2 P[MAXC];
int PN = 0;
vec2 Q[MAXC];
int QN = 0;

// Sutherland-Hodgman of P against the (convex, counter-clockwise) light.
void clip_P_to_light() {
  int n = light_count();
  for (int i = 0; i < n && PN > 0; ++i) {
    vec2 p = light_vertex(i), e = light_vertex((i + 1) % n) - p;
    QN = 0;
    for (int k = 0; k < PN; ++k) {
      ++g_iter;
      vec2 a = P[k], b = P[(k + 1) % PN];
      float da = cross2(e, a - p), db = cross2(e, b - p);
      if (da >= 0.0 && QN < MAXC) Q[QN++] = a;
      if ((da >= 0.0) != (db >= 0.0) && QN < MAXC) Q[QN++] = a + (da / (da - db)) * (b - a);
    }
    PN = QN;
    g_iter += QN;
    for (int k = 0; k < QN; ++k) P[k] = Q[k];
  }
}

// Signed measure of P: shoelace area, or the signed projected solid angle
// from the receiver (Lambert's formula, clipped to the horizon).
float measure_P(int integral) {
  if (PN < 3) return 0.0;
  g_iter += 3 * PN;
  if (integral == ASSM_INTEGRAL_AREA) {
    float s = 0.0;
    for (int i = 0; i < PN; ++i) s += cross2(P[i], P[(i + 1) % PN]);
    return 0.5 * s;
  }
  vec3 c[MAXC + 1];
  int m = 0;
  for (int i = 0; i < PN; ++i) {
    vec3 a = vec3(P[i], 0.0) - R_pp, b = vec3(P[(i + 1) % PN], 0.0) - R_pp;
    float da = dot(R_np, a), db = dot(R_np, b);
    if (da >= 0.0) c[m++] = a;
    if ((da >= 0.0) != (db >= 0.0)) c[m++] = a + (da / (da - db)) * (b - a);
  }
  if (m < 3) return 0.0;
  float sum = 0.0;
  for (int i = 0; i < m; ++i) sum += lambert_edge(c[i], c[(i + 1) % m], R_np);
  return 0.5 * sum;
}

#include "round_light.glsl"

float light_measure(int integral) {
  if (light_round()) return round_light_measure(integral);
  PN = light_count();
  for (int i = 0; i < PN; ++i) P[i] = light_vertex(i);
  return measure_P(integral);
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
float edge_contribution(vec2 a, vec2 b, int integral) {
  if (light_round()) return round_edge_contribution(a, b, integral);
  float la = length(a), lb = length(b);
  if (la < 1e-20 || lb < 1e-20 || abs(cross2(a, b)) < 1e-12 * la * lb) return 0.0;
  if (segment_misses_light(a, b)) return 0.0;
  PN = 3;
  P[0] = vec2(0.0);
  P[1] = a;
  P[2] = b;
  clip_P_to_light();
  float t = measure_P(integral);
  vec2 da = a / la, db = b / lb;
  float sweep = cross2(da, db);
  int ea, eb;
  float ra = border_distance(da, ea), rb = border_distance(db, eb);
  int n = light_count();
  PN = 0;
  P[PN++] = vec2(0.0);
  P[PN++] = ra * da;
  g_iter += n;
  if (ea != eb) {
    if (sweep > 0.0) {
      for (int k = (ea + 1) % n, s = 0; s < n; k = (k + 1) % n, ++s) {
        P[PN++] = light_vertex(k);
        if (k == eb) break;
      }
    } else {
      for (int k = ea, s = 0; s < n; k = (k + n - 1) % n, ++s) {
        P[PN++] = light_vertex(k);
        if (k == (eb + 1) % n) break;
      }
    }
  }
  P[PN++] = rb * db;
  return t - measure_P(integral);
}

uint block_mask(ivec2 t) {
  return uint(occluded(t)) | uint(occluded(t + ivec2(1, 0))) << 1 |
         uint(occluded(t + ivec2(1, 1))) << 2 | uint(occluded(t + ivec2(0, 1))) << 3;
}

// --- section 3: kernel (eq. 1), refinement, classification -------------------
vec2 kernel_half(float z_min) {
  float zp = -R_p.z;
  return vec2(light.half_x, light.half_y) * R_kscale * (depth_term(z_min) - depth_term(zp)) * R_res / (2.0 * R_tan);
}

vec2 level_bounds(int l, vec2 c, vec2 h) {
  float s = exp2(float(l));
  ivec2 lo = ivec2(floor((c - h) / s)), hi = ivec2(floor((c + h) / s));
  vec2 b = vec2(INF, -INF);
  for (int j = lo.y; j <= hi.y; ++j)
    for (int i = lo.x; i <= hi.x; ++i) {
      ++g_iter;
      vec2 v = hsm_at(l, ivec2(i, j));
      b = vec2(min(b.x, v.x), max(b.y, v.y));
    }
  return b;
}

// Returns ASSM class 0 lit, 1 umbra, 2 penumbra; `h` the final kernel half
// size in texels, `level` the HSM level of the last refinement.
int classify(out vec2 h, out int level) {
  float zp = -R_p.z;
  float z_min = hsm_at(hsm_top(), ivec2(0)).x;
  h = vec2(0.0);
  level = 0;
  if (!(z_min < zp - R_bias)) return 0;
  vec2 c = image_coords(R_p);
  vec2 b = vec2(z_min, INF);
  for (int it = 0; it < ASSM_KERNEL_REFINEMENTS; ++it) {
    h = kernel_half(z_min);
    float w = 2.0 * max(h.x, h.y);
    level = clamp(int(floor(log2(max(w, 1.0)))), 0, hsm_top());
    b = level_bounds(level, c, h);
    if (!(b.x < zp - R_bias)) return 0;
    if (!(b.x > z_min)) break;
    z_min = b.x;
  }
  h = kernel_half(z_min);
  // Umbra needs every sample to occlude: the HSM sees depths only, so the
  // samples around p' must pass the tangent-plane test too (a receiver
  // sloped away from the light has its own samples closer than p).
  return b.y < zp - R_bias && block_mask(ivec2(floor(c - 0.5))) == 15u ? 1 : 2;
}

ivec2 holder_texel(ivec2 t, int k) { return t + ivec2((k == 1 || k == 2) ? 1 : 0, k >= 2 ? 1 : 0); }

// True when the tile of 8x8 blocks at `t0` has no occluder (HSM level 3).
bool tile_is_empty(ivec2 t0) {
  int l = min(R_level + 3, hsm_top());
  ivec2 lo = t0 >> (l - R_level), hi = (t0 + 8) >> (l - R_level);
  float m = INF;
  g_iter += 4;
  for (int j = lo.y; j <= hi.y; ++j)
    for (int i = lo.x; i <= hi.x; ++i) m = min(m, hsm_at(l, ivec2(i, j)).x);
  return !(m < -R_p.z - R_bias);
}

// True when every sample of the tile occludes (so its blocks have mask 0xF
// and no contour edge): all depths closer than p (HSM level 3 max) and the
// tangent-plane test passed at the 8 corners of the tile's (x, y, depth)
// box, which bound n.(s - p) since it is multilinear in x, y and z.
bool tile_is_full(ivec2 t0) {
  int l = min(R_level + 3, hsm_top());
  ivec2 lo = t0 >> (l - R_level), hi = (t0 + 8) >> (l - R_level);
  vec2 b = vec2(INF, -INF);
  g_iter += 12;
  for (int j = lo.y; j <= hi.y; ++j)
    for (int i = lo.x; i <= hi.x; ++i) {
      vec2 v = hsm_at(l, ivec2(i, j));
      b = vec2(min(b.x, v.x), max(b.y, v.y));
    }
  if (!(b.y < -R_p.z - R_bias)) return false;
  for (int k = 0; k < 8; ++k) {
    vec2 uv = vec2(t0 + ivec2((k & 1) * 8, ((k >> 1) & 1) * 8)) + 0.5;
    float z = (k & 4) != 0 ? b.y : b.x;
    if (!(dot(R_n, sample_position(uv, z) - R_p) > R_bias)) return false;
  }
  return true;
}

// Sets the R_* receiver globals from a world-space point and normal for the
// light's shadow map; false when the point is not in front of the light.
bool set_receiver(vec3 world, vec3 normal) {
  R_p = (light.shadow_view * vec4(world, 1.0)).xyz;
  R_n = normalize(mat3(light.shadow_view) * normal);
  R_res0 = R_res = light.map_resolution;
  R_tan = light.frustum_tan;
  R_ortho = light.orthographic > 0.0;
  R_bias0 = R_bias = light.bias_scale * 2.0 * R_tan * (R_ortho ? 1.0 : -R_p.z) / R_res;
  R_M = mat3(1.0);
  R_o = vec3(0.0);
  R_kscale = 1.0;
  int kind = int(light.plane_kind);
  if (kind == ASSM_PLANE_SPHERE) {
    // The disk through the centre facing p (as Cycles samples a sphere
    // light): normal d from p to the centre, basis e1, e2 with e1 x e2 = d.
    vec3 d = -normalize(R_p);
    vec3 e1 = normalize(cross(vec3(0.0, 1.0, 0.0), d));
    vec3 e2 = cross(d, e1);
    R_M = transpose(mat3(e1, e2, d));
    // The disk leans from the map's plane by acos(d.z): its image in the
    // map grows by up to 1 / cos.
    R_kscale = 1.0 / max(d.z, ASSM_SPHERE_TILT_MIN_COS);
  } else if (kind == ASSM_PLANE_SUN) {
    // Directions through the plane at unit distance towards the sun.
    R_o = R_p + vec3(0.0, 0.0, 1.0);
  }
  R_pp = R_M * (R_p - R_o);
  R_np = R_M * R_n;
  return -R_p.z > 0.0;
}

#include "contour_walk.glsl"
#include "light_levels.glsl"
#include "baselines.glsl"
