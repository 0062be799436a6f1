// Round lights' exact soft-shadow measures, part of soft_visibility.glsl
// (after light_polygon.glsl, whose measure the slivers use); CPU reference:
// native/core/radial_integration.cpp round_*.
// --- round lights (disk, ellipse, sphere, sun): exact, edge by edge --------
// The light is the ellipse x^2/a^2 + y^2/b^2 <= 1 of the plane (a = b for
// disks); the map (x / a, y / b) takes it to the unit disk and keeps area
// ratios.
bool light_round() { return light.round_axes.x > 0.0; }
vec2 light_axes() { return light.round_axes; }

// The full measure: the area pi a b, or Lambert's sum along the ellipse as
// a polygon of ASSM_ROUND_SEGMENTS edges clipped to the receiver's horizon
// as it streams (the chord where it dips below closes it).
float round_light_measure(Receiver r, int integral) {
  vec2 ab = light_axes();
  if (integral == ASSM_INTEGRAL_AREA) return PI * ab.x * ab.y;
  // The polygon scaled to the ellipse's area.
  const float n = float(ASSM_ROUND_SEGMENTS);
  ab *= sqrt(2.0 * PI / (n * sin(2.0 * PI / n)));
  if (r.facet_clips) {
    // Two planes clip it: the sum of its triangles from the centre, each
    // clipped by polygon_measure (the measure is additive, and the shared
    // sides' terms cancel).
    float fan = 0.0;
    Polygon T;
    T.n = 3;
    T.v[0] = vec2(0.0);
    for (int k = 0; k < ASSM_ROUND_SEGMENTS; ++k) {
      float t0 = 2.0 * PI * float(k) / n, t1 = 2.0 * PI * float(k + 1) / n;
      T.v[1] = vec2(ab.x * cos(t0), ab.y * sin(t0));
      T.v[2] = vec2(ab.x * cos(t1), ab.y * sin(t1));
      fan += polygon_measure(r, T, integral);
    }
    return fan;
  }
  float sum = 0.0;
  vec3 prev = vec3(ab.x, 0.0, 0.0) - r.pp;
  float dprev = dot(r.np, prev);
  vec3 exit_pt = vec3(0.0), first_entry = vec3(0.0);
  bool pending_exit = false, have_first_entry = false;
  for (int k = 1; k <= ASSM_ROUND_SEGMENTS; ++k) {
    float t = 2.0 * PI * float(k) / float(ASSM_ROUND_SEGMENTS);
    vec3 cur = vec3(ab.x * cos(t), ab.y * sin(t), 0.0) - r.pp;
    float dcur = dot(r.np, cur);
    if (dprev >= 0.0 && dcur >= 0.0) {
      sum += lambert_edge(prev, cur, r.np);
    } else if (dprev >= 0.0) {  // leaves the horizon
      vec3 c = prev + (dprev / (dprev - dcur)) * (cur - prev);
      sum += lambert_edge(prev, c, r.np);
      exit_pt = c;
      pending_exit = true;
    } else if (dcur >= 0.0) {  // comes back: the horizon chord closes the gap
      vec3 c = prev + (dprev / (dprev - dcur)) * (cur - prev);
      if (pending_exit) sum += lambert_edge(exit_pt, c, r.np);
      else first_entry = c;
      have_first_entry = have_first_entry || !pending_exit;
      pending_exit = false;
      sum += lambert_edge(c, cur, r.np);
    }
    prev = cur;
    dprev = dcur;
  }
  if (pending_exit && have_first_entry) sum += lambert_edge(exit_pt, first_entry, r.np);
  g_iter += ASSM_ROUND_SEGMENTS;
  return 0.5 * sum;
}

// T - W (core/radial_integration.h) for the back-projected edge a -> b
// against the ellipse: only the part of the edge inside it counts, and
// there it is minus the sliver between that part and the ellipse's arc at
// the same angles (chord p -> q, out to the rim, back along the arc, in).
float round_edge_contribution(Receiver r, vec2 a, vec2 b, int integral) {
  vec2 ab = light_axes();
  vec2 A = a / ab, d = b / ab - A;
  float qa = dot(d, d), qb = 2.0 * dot(A, d), qc = dot(A, A) - 1.0;
  float disc = qb * qb - 4.0 * qa * qc;
  if (!(qa > 1e-30) || !(disc > 0.0)) return 0.0;
  float root = sqrt(disc);
  float s0 = max(0.0, (-qb - root) / (2.0 * qa)), s1 = min(1.0, (-qb + root) / (2.0 * qa));
  if (!(s1 > s0)) return 0.0;
  vec2 p = A + s0 * d, q = A + s1 * d;  // in the unit disk
  // An edge in line with the centre adds nothing (as for polygon lights).
  if (abs(cross2(A, A + d)) < 1e-12 * length(A) * length(A + d)) return 0.0;
  float sweep = atan(cross2(p, q), dot(p, q));
  if (integral == ASSM_INTEGRAL_AREA) return ab.x * ab.y * 0.5 * (cross2(p, q) - sweep);
  float lp = length(p), lq = length(q);
  if (lp < 1e-12 || lq < 1e-12) return 0.0;
  int k = clamp(int(ceil(abs(sweep) / (2.0 * PI / float(ASSM_ROUND_SEGMENTS)))), 1, MAXC - 5);
  float tq = atan(q.y, q.x);
  Polygon sliver;
  sliver.n = 0;
  sliver.v[sliver.n++] = p * ab;
  sliver.v[sliver.n++] = q * ab;
  for (int i = 0; i <= k; ++i) {  // q's rim point back to p's
    float t = tq - sweep * float(i) / float(k);
    sliver.v[sliver.n++] = vec2(cos(t), sin(t)) * ab;
  }
  g_iter += k;
  return polygon_measure(r, sliver, integral);
}
