// Section 4.2's measures of light-plane polygons: the light's corners, a
// polygon clipped to the light, and its signed measure seen from a
// receiver. Part of soft_visibility.glsl; the CPU twin is
// native/core/radial_integration.cpp.

int light_count() { return int(light.vertex_count); }
vec2 light_vertex(int k) {
  vec4 v = light.polygon[k >> 1];
  return (k & 1) == 0 ? v.xy : v.zw;
}
float cross2(vec2 u, vec2 v) { return u.x * v.y - u.y * v.x; }

// A polygon of the light plane (counter-clockwise for positive measures).
struct Polygon {
  vec2 v[MAXC];
  int n;
};

// Sutherland-Hodgman of P against the (convex, counter-clockwise) light.
void clip_to_light(inout Polygon P) {
  int n = light_count();
  Polygon Q;
  for (int i = 0; i < n && P.n > 0; ++i) {
    vec2 p = light_vertex(i), e = light_vertex((i + 1) % n) - p;
    Q.n = 0;
    for (int k = 0; k < P.n; ++k) {
      ++g_iter;
      vec2 a = P.v[k], b = P.v[(k + 1) % P.n];
      float da = cross2(e, a - p), db = cross2(e, b - p);
      if (da >= 0.0 && Q.n < MAXC) Q.v[Q.n++] = a;
      if ((da >= 0.0) != (db >= 0.0) && Q.n < MAXC) Q.v[Q.n++] = a + (da / (da - db)) * (b - a);
    }
    P.n = Q.n;
    g_iter += Q.n;
    for (int k = 0; k < Q.n; ++k) P.v[k] = Q.v[k];
  }
}

// Signed measure of P: shoelace area, or the signed projected solid angle
// from the receiver (Lambert's formula, clipped to its horizon).
float polygon_measure(Receiver r, Polygon P, int integral) {
  if (P.n < 3) return 0.0;
  g_iter += 3 * P.n;
  if (integral == ASSM_INTEGRAL_AREA) {
    float s = 0.0;
    for (int i = 0; i < P.n; ++i) s += cross2(P.v[i], P.v[(i + 1) % P.n]);
    return 0.5 * s;
  }
  vec3 c[MAXC + 1];
  int m = 0;
  for (int i = 0; i < P.n; ++i) {
    vec3 a = vec3(P.v[i], 0.0) - r.pp, b = vec3(P.v[(i + 1) % P.n], 0.0) - r.pp;
    float da = dot(r.np, a), db = dot(r.np, b);
    if (da >= 0.0) c[m++] = a;
    if ((da >= 0.0) != (db >= 0.0)) c[m++] = a + (da / (da - db)) * (b - a);
  }
  if (m < 3) return 0.0;
  float sum = 0.0;
  if (r.facet_clips) {  // and to the facet's plane (core/radial_integration.cpp)
    vec3 d[MAXC + 2];
    int k = 0;
    for (int i = 0; i < m; ++i) {
      vec3 a = c[i], b = c[(i + 1) % m];
      float da = dot(r.fp, a), db = dot(r.fp, b);
      if (da >= 0.0) d[k++] = a;
      if ((da >= 0.0) != (db >= 0.0)) d[k++] = a + (da / (da - db)) * (b - a);
    }
    for (int i = 0; i < k; ++i) sum += lambert_edge(d[i], d[(i + 1) % k], r.np);
    return k < 3 ? 0.0 : 0.5 * sum;
  }
  for (int i = 0; i < m; ++i) sum += lambert_edge(c[i], c[(i + 1) % m], r.np);
  return 0.5 * sum;
}
