// The receiver being shaded, in light space, and what it reads of its
// light's shadow map and HSM (section 3): every function of the soft passes
// takes it as an argument. Part of soft_visibility.glsl; the CPU twin is
// Receiver in native/core/soft_visibility.h.

struct Receiver {
  vec3 p;       // position; its depth is z_p = -p.z
  vec3 n;       // unit normal
  float bias;   // metres
  float res;    // shadow-map resolution at `level`
  float tan;    // tan of the frustum's half angle (orthographic: half width)
  bool ortho;   // orthographic shadow map (sun)
  // The back-projection plane (section 4.2) as a frame in which it is z = 0
  // with the light centre at the origin: x_plane = M (x - o). Identity for
  // area lights; see receiver_at().
  mat3 M;
  vec3 o;
  vec3 pp;       // the receiver in that frame
  vec3 np;
  // The facet's normal (light space, and in that frame), whether p has one
  // and whether its plane clips the light (Receiver::facet in
  // core/soft_visibility.h; set by with_facet()). Occluders are tested
  // against the facet's plane too (above_planes).
  vec3 fl;
  vec3 fp;
  bool has_facet;
  bool facet_clips;
  float kscale;  // kernel growth for a light plane tilted from the map's
  // Section 5.1: the HSM level the contour walk reads (its min depths), and
  // the level-0 values that at_level() scales.
  int level;
  float res0;
  float bias0;
};

// The receiver at a world-space point and normal for the light's shadow map.
Receiver receiver_at(vec3 world, vec3 normal) {
  Receiver r;
  r.p = (light.shadow_view * vec4(world, 1.0)).xyz;
  r.n = normalize(mat3(light.shadow_view) * normal);
  r.res0 = r.res = light.map_resolution;
  r.tan = light.frustum_tan;
  r.ortho = light.orthographic > 0.0;
  r.bias0 = r.bias = light.bias_scale * 2.0 * r.tan * (r.ortho ? 1.0 : -r.p.z) / r.res;
  r.level = 0;
  r.M = mat3(1.0);
  r.o = vec3(0.0);
  r.kscale = 1.0;
  int kind = int(light.plane_kind);
  if (kind == ASSM_PLANE_SPHERE) {
    // The disk through the centre facing p (as Cycles samples a sphere
    // light): normal d from p to the centre, basis e1, e2 with e1 x e2 = d.
    vec3 d = -normalize(r.p);
    vec3 e1 = normalize(cross(vec3(0.0, 1.0, 0.0), d));
    vec3 e2 = cross(d, e1);
    r.M = transpose(mat3(e1, e2, d));
    // The disk leans from the map's plane by acos(d.z): its image in the
    // map grows by up to 1 / cos.
    r.kscale = 1.0 / max(d.z, ASSM_SPHERE_TILT_MIN_COS);
  } else if (kind == ASSM_PLANE_SUN) {
    // Directions through the plane at unit distance towards the sun.
    r.o = r.p + vec3(0.0, 0.0, 1.0);
  }
  r.pp = r.M * (r.p - r.o);
  r.np = r.M * r.n;
  r.fl = r.fp = vec3(0.0);
  r.has_facet = r.facet_clips = false;
  return r;
}

// Whether the receiver is in front of the light (its map sees it).
bool in_front(Receiver r) { return -r.p.z > 0.0; }

// Reads HSM level L as the shadow map: texels of 2^L, the min depth, and a
// depth bias grown with the texel (core/soft_visibility.h receiver_at_level).
Receiver at_level(Receiver r, int level) {
  r.level = level;
  r.res = r.res0 / exp2(float(level));
  r.bias = level > 0 ? r.bias0 * ASSM_LEVEL_BIAS * exp2(float(level)) : r.bias0;
  return r;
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

float depth_at(Receiver r, ivec2 t) {
  if (any(lessThan(t, ivec2(0))) || any(greaterThanEqual(t, ivec2(int(r.res))))) return INF;
  // An if, not ?: (which may evaluate both sides): most pixels read level 0.
  if (r.level == 0) return texelFetch(shadow_map, t, 0).r;
  return hsm_fetch(t, r.level).r;
}

vec3 sample_position(Receiver r, vec2 texel_coords, float z) {
  vec2 ndc = texel_coords / r.res * 2.0 - 1.0;
  return vec3(ndc * r.tan * (r.ortho ? 1.0 : z), -z);
}

// Whether the sample s is above p's tangent plane and, where p has one,
// its facet's plane (core/soft_visibility.h Receiver::above_planes).
bool above_planes(Receiver r, vec3 s) {
  vec3 d = s - r.p;
  return dot(r.n, d) > r.bias && (!r.has_facet || dot(r.fl, d) > r.bias);
}

// Closer to the light than p and above p's planes (see
// core/soft_visibility.h Receiver::occluded_by).
bool occluded(Receiver r, ivec2 t) {
  float z = depth_at(r, t);
  if (!(z < -r.p.z - r.bias)) return false;
  return above_planes(r, sample_position(r, vec2(t) + 0.5, z));
}

// The texel coordinates of light-space point p in r's map (at its level).
vec2 image_coords(Receiver r, vec3 p) { return (p.xy / (r.tan * (r.ortho ? 1.0 : -p.z)) + 1.0) * 0.5 * r.res; }

// A light-space point back-projected from p onto the light plane (section
// 4.2), in the plane's frame, with what bounded_edge needs where its image
// is unbounded: a sample behind p's plane parallel to a tilted disk (core/
// visibility_terms.h LiftedPoint).
struct Lifted {
  vec2 at;       // its image (used where bounded)
  vec3 plane;    // the point in the light plane's frame
  bool bounded;  // in front of p's plane, imaged within lift_bound()
};

vec2 lift_bound() { return ASSM_LIFT_BOUND * vec2(light.half_x, light.half_y); }

Lifted lift_point(Receiver r, vec3 x) {
  Lifted l;
  l.plane = r.M * (x - r.o);
  float w = l.plane.z - r.pp.z, k = -r.pp.z / w;
  l.at = r.pp.xy + (l.plane.xy - r.pp.xy) * k;
  l.bounded = w > 0.0 && all(lessThanEqual(abs(l.at), lift_bound()));
  return l;
}

// The homogeneous image (Y, W) of a plane-frame point, before lift_point's
// division, and its signed distances to the bound's sides (>= 0 inside).
vec3 homogeneous_lift(Receiver r, vec3 x) {
  float w = x.z - r.pp.z;
  return vec3(r.pp.xy * w + (x.xy - r.pp.xy) * -r.pp.z, w);
}
vec4 bound_sides(vec3 h) {
  vec2 b = lift_bound();
  return vec4(b.x * h.z - h.x, b.x * h.z + h.x, b.y * h.z - h.y, b.y * h.z + h.y);
}

// The edge a -> b back-projected: its part in front of p imaged within the
// bound, clipped in homogeneous coordinates; false where none is (core/
// visibility_terms.h bounded_edge: the same radial integral, behind p left out).
bool bounded_edge(Receiver r, Lifted a, Lifted b, out vec2 ya, out vec2 yb) {
  ya = a.at;
  yb = b.at;
  if (a.bounded && b.bounded) return true;
  g_iter += 4;  // the loop below (soft_visibility.glsl counts llvmpipe's iterations)
  vec3 ha = homogeneous_lift(r, a.plane), hb = homogeneous_lift(r, b.plane);
  vec4 fa = bound_sides(ha), fb = bound_sides(hb);
  float t0 = 0.0, t1 = 1.0;
  for (int k = 0; k < 4; ++k) {
    if (fa[k] < 0.0 && fb[k] < 0.0) return false;
    if (fa[k] < 0.0) t0 = max(t0, fa[k] / (fa[k] - fb[k]));
    else if (fb[k] < 0.0) t1 = min(t1, fa[k] / (fa[k] - fb[k]));
  }
  if (!(t0 < t1)) return false;
  vec3 ca = mix(ha, hb, t0), cb = mix(ha, hb, t1);
  if (!(ca.z > 0.0 && cb.z > 0.0)) return false;
  if (!a.bounded) ya = ca.xy / ca.z;
  if (!b.bounded) yb = cb.xy / cb.z;
  return true;
}

// Eq. (1)'s depth term: 1/z for a light at the map's origin, -z for a
// directional one (the penumbra grows as tan * (z_p - z_occ)).
float depth_term(Receiver r, float z) { return r.ortho ? -z : 1.0 / z; }

int hsm_size(Receiver r, int l) { return max(int(r.res0) >> l, 1); }

vec2 hsm_at(Receiver r, int l, ivec2 t) {
  ivec2 n = ivec2(hsm_size(r, l));
  if (any(lessThan(t, ivec2(0))) || any(greaterThanEqual(t, n))) return vec2(INF);
  return hsm_fetch(t, l);
}

int hsm_top() { return textureQueryLevels(hsm) - 1; }
