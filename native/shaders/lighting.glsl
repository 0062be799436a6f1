// Unshadowed irradiance of one light at a receiver (p, n). Area lights use
// Lambert's polygon formula with the polygon clipped to the receiver's
// horizon; the CPU twin is native/core/polygon_irradiance.cpp. Included by
// the shading passes and by soft_visibility.glsl (once: the guard).
#ifndef ASSM_LIGHTING_GLSL
#define ASSM_LIGHTING_GLSL

#define ASSM_MAX_POLY (ASSM_ELLIPSE_VERTICES + 1)

// Lambert's formula, one edge's term: the angle the edge (a, b), given
// relative to the receiver, subtends there, times the cosine between the
// normal of the plane through it and the receiver's normal n. Half the sum
// over a polygon's edges is its projected solid angle (signed by winding).
float lambert_edge(vec3 a, vec3 b, vec3 n) {
  a = normalize(a);
  b = normalize(b);
  vec3 g = cross(a, b);
  float len = length(g);
  return len > 1e-12 ? atan(len, dot(a, b)) * dot(n, g / len) : 0.0;
}

// Projected solid angle of the polygon v[0..count) given relative to p.
float polygon_projected_solid_angle(inout vec3 v[ASSM_MAX_POLY], int count, vec3 n) {
  // Sutherland-Hodgman against the horizon plane n.x >= 0.
  vec3 c[ASSM_MAX_POLY + 1];
  int m = 0;
  for (int i = 0; i < count; ++i) {
    vec3 a = v[i];
    vec3 b = v[(i + 1) % count];
    float da = dot(n, a), db = dot(n, b);
    if (da >= 0.0) c[m++] = a;
    if ((da >= 0.0) != (db >= 0.0)) c[m++] = a + (da / (da - db)) * (b - a);
  }
  if (m < 3) return 0.0;
  float sum = 0.0;
  for (int i = 0; i < m; ++i) sum += lambert_edge(c[i], c[(i + 1) % m], n);
  return 0.5 * abs(sum);
}

// A disk light's projected solid angle n . F where the whole disk is above
// the horizon, F its vector irradiance (core/lighting.cpp has the formula);
// -1 where it reaches below.
float disk_projected_solid_angle(vec3 centre, vec3 z, float radius, vec3 p, vec3 n) {
  float nz = dot(n, z);
  if (dot(n, centre - p) < radius * length(n - nz * z)) return -1.0;
  vec3 w = p - centre;
  float h = dot(w, z);
  vec3 f = w - h * z;
  float rho2 = dot(f, f), rho = sqrt(rho2), r2 = radius * radius, h2 = h * h;
  float s = h2 + rho2 + r2;
  float q = sqrt((h2 + (rho - radius) * (rho - radius)) * (h2 + (rho + radius) * (rho + radius)));
  float k = -PI * r2 / (q * (s + q));
  return k * (2.0 * h * dot(n, f) + (s + q - 2.0 * rho2) * nz);
}

float area_light_projected_solid_angle(LightParams L, vec3 p, vec3 n) {
  vec3 centre = L.position_type.xyz;
  // One-sided emitter: nothing behind the light's plane receives light.
  if (dot(p - centre, L.direction_shape.xyz) <= 0.0) return 0.0;
  vec3 u = L.axis_u.xyz * L.axis_u.w;
  vec3 v = L.axis_v.xyz * L.axis_v.w;
  bool ellipse = int(L.direction_shape.w) == ASSM_SHAPE_ELLIPSE;
  vec3 d = centre - p;
  float dist = length(d);
  if (max(L.axis_u.w, L.axis_v.w) < ASSM_SMALL_LIGHT_RATIO * dist) {
    // The point limit (ASSM_SMALL_LIGHT_RATIO).
    float area = L.axis_u.w * L.axis_v.w * (ellipse ? PI : 4.0);
    vec3 l = d / dist;
    return area * max(-dot(L.direction_shape.xyz, l), 0.0) * max(dot(n, l), 0.0) / (dist * dist);
  }
  if (ellipse && L.axis_u.w == L.axis_v.w) {  // a disk: exact while above the horizon
    float e = disk_projected_solid_angle(centre, L.direction_shape.xyz, L.axis_u.w, p, n);
    if (e >= 0.0) return e;
  }
  vec3 poly[ASSM_MAX_POLY];
  int count;
  if (ellipse) {
    // Regular polygon of the ellipse's area: circumradius scaled by
    // sqrt(2 pi / (N sin(2 pi / N))).
    const float N = float(ASSM_ELLIPSE_VERTICES);
    float k = sqrt(2.0 * PI / (N * sin(2.0 * PI / N)));
    for (int i = 0; i < ASSM_ELLIPSE_VERTICES; ++i) {
      float a = 2.0 * PI * float(i) / N;
      poly[i] = centre + k * (cos(a) * u + sin(a) * v) - p;
    }
    count = ASSM_ELLIPSE_VERTICES;
  } else {
    poly[0] = centre - u - v - p;
    poly[1] = centre + u - v - p;
    poly[2] = centre + u + v - p;
    poly[3] = centre - u + v - p;
    count = 4;
  }
  return polygon_projected_solid_angle(poly, count, n);
}

// Cycles' spot cone (kernel/light spot_light_attenuation): the cosine to the
// spot axis, zero outside spot_size / 2, times a smoothstep over the blend.
float spot_attenuation(LightParams L, vec3 to_receiver) {
  float c = dot(to_receiver, L.direction_shape.xyz);
  float t = c - L.spot_cos;
  if (t <= 0.0) return 0.0;
  return t < L.spot_blend ? c * smoothstep(0.0, 1.0, t / L.spot_blend) : c;
}

// The disk of a point or spot light with a radius integrated exactly where
// its cone is above the horizon (and, for a spot, past the blend; 0 wholly
// outside the spot): -1 elsewhere. The derivation is in core/lighting.cpp's twin.
float disk_cone_irradiance(LightParams L, int type, vec3 c, float r, vec3 p, vec3 n) {
  vec3 d = c - p;
  float dist2 = max(dot(d, d), 1e-12), cone2 = dist2 + r * r;
  vec3 u = d * inversesqrt(dist2);
  float nu = dot(n, u);
  bool above = nu > 0.0 && nu * nu * cone2 >= r * r;
  if (type == ASSM_LIGHT_POINT) return above ? nu / cone2 : -1.0;
  if (type != ASSM_LIGHT_SPOT) return -1.0;
  float sin2 = r * r / cone2, cos_a = sqrt(dist2 / cone2), sin_a = sqrt(sin2);
  vec3 a = L.direction_shape.xyz;
  float cos_b = -dot(a, u), sin_b = sqrt(max(1.0 - cos_b * cos_b, 0.0));
  if (cos_b < cos_a && cos_b * cos_a + sin_b * sin_a <= L.spot_cos) return 0.0;  // outside the spot
  if (!above || !(sin2 > 1e-12)) return -1.0;  // a cone too narrow for float: the spiral
  if (!(cos_b * cos_a - sin_b * sin_a >= L.spot_cos + L.spot_blend) || !(cos_b > 0.0)) return -1.0;
  float omc = sin2 / (1.0 + cos_a);
  float au = -cos_b, na = dot(n, a);
  float pxx = omc * omc * (2.0 + cos_a), pzz = 2.0 * omc * (1.0 + cos_a + cos_a * cos_a);
  return -(pxx * (na - nu * au) + pzz * nu * au) / (3.0 * r * r);
}

// RGB irradiance (W/m^2) from the light, ignoring occlusion.
vec3 unshadowed_irradiance(LightParams L, vec3 p, vec3 n) {
  int type = int(L.position_type.w);
  vec3 e = L.emission.rgb;
  if (type == ASSM_LIGHT_AREA) return e * area_light_projected_solid_angle(L, p, n);
  if (type == ASSM_LIGHT_SUN) return e * max(dot(n, -L.direction_shape.xyz), 0.0);
  // Point and spot: intensity / d^2 with the receiver's cosine. With a
  // radius, Cycles 3.4 samples the disk through the centre facing the
  // receiver (radiance I / (pi r^2)) and evaluates the cone from each sample
  // point, which softens the cone's edge: the same integral here, over a
  // fixed spiral of ASSM_DISK_SAMPLES points.
  vec3 c = L.position_type.xyz;
  float r = L.emission.w;
  float f = 0.0;
  if (r > 0.0) {
    float closed = disk_cone_irradiance(L, type, c, r, p, n);
    if (closed >= 0.0) return e * closed;
    vec3 nd = normalize(p - c);
    vec3 t1 = normalize(abs(nd.x) < 0.9 ? cross(nd, vec3(1.0, 0.0, 0.0)) : cross(nd, vec3(0.0, 1.0, 0.0)));
    vec3 t2 = cross(nd, t1);
    for (int k = 0; k < ASSM_DISK_SAMPLES; ++k) {
      float rho = r * sqrt((float(k) + 0.5) / float(ASSM_DISK_SAMPLES)), phi = 2.39996323 * float(k);
      vec3 d = c + rho * (cos(phi) * t1 + sin(phi) * t2) - p;
      float dist2 = max(dot(d, d), 1e-12);
      vec3 l = d * inversesqrt(dist2);
      float g = max(dot(n, l), 0.0) * max(dot(nd, -l), 0.0) / dist2;
      if (type == ASSM_LIGHT_SPOT) g *= spot_attenuation(L, -l);
      f += g;
    }
    f /= float(ASSM_DISK_SAMPLES);
  } else {
    vec3 d = c - p;
    float dist2 = max(dot(d, d), 1e-12);
    vec3 l = d * inversesqrt(dist2);
    f = max(dot(n, l), 0.0) / dist2;
    if (type == ASSM_LIGHT_SPOT) f *= spot_attenuation(L, -l);
  }
  return e * f;
}

// The visibility of a receiver (p, n) that this map owns but does not hold
// (map_covers): nothing is known of its occluders, so it is never counted
// lit. 0 where the light reaches it, 1 where it does not (unlit: the
// Visibility pass's convention).
float uncovered_visibility(vec3 p, vec3 n) {
  // Outside a spot's cone only the blur of its edge by the light's disk
  // reaches (as Cycles samples it): no map covers that, nor hides it.
  if (int(light.position_type.w) == ASSM_LIGHT_SPOT &&
      dot(normalize(p - light.position_type.xyz), light.direction_shape.xyz) <= light.spot_cos)
    return 1.0;
  vec3 e = unshadowed_irradiance(light, p, n);
  return e.x + e.y + e.z > 0.0 ? 0.0 : 1.0;
}

#endif  // ASSM_LIGHTING_GLSL
