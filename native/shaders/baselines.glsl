// The baselines GBP06 and PCSS, part of soft_visibility.glsl (which includes
// this last); CPU reference: native/core/soft_visibility.cpp.
// --- GBP06 -------------------------------------------------------------------
// The back-projection of texel column (axis 0) or row (axis 1) border u at
// depth z onto the light plane: for area lights (the method's case) a line
// parallel to the plane's axes.
float gbp_border(Receiver r, float u, float z, int axis) {
  float w = (u / r.res * 2.0 - 1.0) * r.tan * (r.ortho ? 1.0 : z);
  float k = -r.pp.z / (-z - r.o.z - r.pp.z);
  return r.pp[axis] + (w - r.o[axis] - r.pp[axis]) * k;
}

// The texel of plane-frame corners cs back-projected within the lift bound
// in homogeneous coordinates (Sutherland-Hodgman against the bound's four
// sides; core/visibility_terms.h bounded_polygon): its part behind p's
// plane is left out, its part beyond the bound misses the light.
void bounded_polygon(Receiver r, Lifted cs[4], inout Polygon P) {
  vec3 h[8], g[8];
  int n = 4;
  for (int e = 0; e < 4; ++e) h[e] = homogeneous_lift(r, cs[e].plane);
  for (int k = 0; k < 4 && n > 0; ++k) {
    int m = 0;
    for (int e = 0; e < n; ++e) {
      ++g_iter;
      vec3 a = h[e], b = h[(e + 1) % n];
      float da = bound_sides(a)[k], db = bound_sides(b)[k];
      if (da >= 0.0 && m < 8) g[m++] = a;
      if ((da >= 0.0) != (db >= 0.0) && m < 8) g[m++] = a + (da / (da - db)) * (b - a);
    }
    n = m;
    for (int e = 0; e < n; ++e) h[e] = g[e];
  }
  P.n = 0;
  for (int e = 0; e < n; ++e)
    if (h[e].z > 0.0) P.v[P.n++] = h[e].xy / h[e].z;
}

// [GBP06]: adds each occluding sample's back-projected quad (with gap
// filling) to `occluded`, from sample `cursor` on; true when done.
bool gbp06_resume(Receiver r, vec2 h, int integral, inout float occluded_measure, inout int cursor, int budget) {
  vec2 c = image_coords(r, r.p);
  // Only the kernel's texels inside the map can occlude.
  KernelWalk k = kernel_walk(ivec2(clamp(floor(c - h), 0.0, r.res)), ivec2(clamp(floor(c + h), -1.0, r.res - 1.0)));
  int total = k.tiles.x * k.tiles.y * 64;
  while (cursor < total) {
    if (g_iter > budget) return false;
    int tile = cursor / 64;
    ivec2 origin = k.t0 + 8 * ivec2(tile % k.tiles.x, tile / k.tiles.x);
    if ((cursor & 63) == 0 && tile_is_empty(r, origin)) {
      cursor += 64;
      continue;
    }
    ivec2 s = origin + ivec2(cursor & 7, (cursor >> 3) & 7);
    ++cursor;
    ++g_iter;
    if (any(lessThan(s, k.lo)) || any(greaterThan(s, k.hi)) || !occluded(r, s)) continue;
    int i = s.x, j = s.y;
    float z = depth_at(r, s);
    float x0 = gbp_border(r, float(i), z, 0), x1 = gbp_border(r, float(i + 1), z, 0);
    float y0 = gbp_border(r, float(j), z, 1), y1 = gbp_border(r, float(j + 1), z, 1);
    // Gap filling: stretch each side to the occluding neighbour's border.
    if (occluded(r, s + ivec2(-1, 0))) x0 = min(x0, gbp_border(r, float(i), depth_at(r, s + ivec2(-1, 0)), 0));
    if (occluded(r, s + ivec2(1, 0))) x1 = max(x1, gbp_border(r, float(i + 1), depth_at(r, s + ivec2(1, 0)), 0));
    if (occluded(r, s + ivec2(0, -1))) y0 = min(y0, gbp_border(r, float(j), depth_at(r, s + ivec2(0, -1)), 1));
    if (occluded(r, s + ivec2(0, 1))) y1 = max(y1, gbp_border(r, float(j + 1), depth_at(r, s + ivec2(0, 1)), 1));
    Polygon quad;
    quad.n = 4;
    quad.v[0] = vec2(x0, y0);
    quad.v[1] = vec2(x1, y0);
    quad.v[2] = vec2(x1, y1);
    quad.v[3] = vec2(x0, y1);
    if (int(light.plane_kind) == ASSM_PLANE_SPHERE) {
      // A plane tilted from the map's: the texel's corners back-projected
      // one by one (no gap filling; the method is defined for area lights),
      // within the lift bound (receiver.glsl bounded_edge).
      Lifted cs[4] = Lifted[](lift_point(r, sample_position(r, vec2(i, j), z)),
                              lift_point(r, sample_position(r, vec2(i + 1, j), z)),
                              lift_point(r, sample_position(r, vec2(i + 1, j + 1), z)),
                              lift_point(r, sample_position(r, vec2(i, j + 1), z)));
      for (int e = 0; e < 4; ++e) quad.v[e] = cs[e].at;
      if (!(cs[0].bounded && cs[1].bounded && cs[2].bounded && cs[3].bounded)) bounded_polygon(r, cs, quad);
      if (quad.n < 3) continue;  // wholly behind p's plane or beyond the bound
    }
    if (light_round()) {
      // The texel's measure inside the ellipse: its edges' contributions
      // plus the whole light when it holds the centre (radial integration).
      bool holds = true;
      for (int e = 0; e < quad.n; ++e) holds = holds && cross2(quad.v[(e + 1) % quad.n] - quad.v[e], -quad.v[e]) >= 0.0;
      float m = holds ? light_measure(r, integral) : 0.0;
      for (int e = 0; e < quad.n; ++e) m += round_edge_contribution(r, quad.v[e], quad.v[(e + 1) % quad.n], integral);
      occluded_measure += m;
      continue;
    }
    clip_to_light(quad);
    occluded_measure += polygon_measure(r, quad, integral);
  }
  return true;
}

// --- PCSS --------------------------------------------------------------------
float pcss_visibility(Receiver r) {
  float zp = -r.p.z;
  float z_min = hsm_at(r, hsm_top(), ivec2(0)).x;
  if (!(z_min < zp - r.bias)) return 1.0;
  vec2 c = image_coords(r, r.p);
  vec2 hs = kernel_half(r, z_min);
  ivec2 ns = clamp(ivec2(ceil(2.0 * hs)) + 1, ivec2(1), ivec2(ASSM_PCSS_SEARCH_SAMPLES));
  float sum = 0.0;
  int blockers = 0;
  for (int b = 0; b < ns.y; ++b)
    for (int a = 0; a < ns.x; ++a) {
      vec2 f = vec2(ns.x > 1 ? 2.0 * float(a) / float(ns.x - 1) - 1.0 : 0.0,
                    ns.y > 1 ? 2.0 * float(b) / float(ns.y - 1) - 1.0 : 0.0);
      ivec2 s = ivec2(floor(c + f * hs));
      if (occluded(r, s)) {
        sum += depth_at(r, s);
        ++blockers;
      }
    }
  if (blockers == 0) return 1.0;
  vec2 hf = max(kernel_half(r, sum / float(blockers)), vec2(0.5));
  ivec2 nf = clamp(ivec2(ceil(2.0 * hf)) + 1, ivec2(1), ivec2(ASSM_PCSS_FILTER_SAMPLES));
  int lit = 0;
  for (int b = 0; b < nf.y; ++b)
    for (int a = 0; a < nf.x; ++a) {
      vec2 f = vec2(nf.x > 1 ? 2.0 * float(a) / float(nf.x - 1) - 1.0 : 0.0,
                    nf.y > 1 ? 2.0 * float(b) / float(nf.y - 1) - 1.0 : 0.0);
      lit += occluded(r, ivec2(floor(c + f * hf))) ? 0 : 1;
    }
  return float(lit) / float(nf.x * nf.y);
}
