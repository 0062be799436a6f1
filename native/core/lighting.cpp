#include "core/lighting.h"

#include "core/lambert_sum.h"
#include "core/polygon_irradiance.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace assm {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

// Unit-radius offsets of a sphere light's fixed spiral of ASSM_DISK_SAMPLES
// points (radius sqrt((k + 0.5) / N), golden angle k), and the unit circle
// of the ellipse's polygon: the same float expressions the per-pixel loops
// evaluated, computed once.
struct DiskSpiral {
  std::array<glm::vec3, ASSM_DISK_SAMPLES> point{};  // (rho / r, cos phi, sin phi)
  DiskSpiral() {
    for (int k = 0; k < ASSM_DISK_SAMPLES; ++k) {
      const float phi = 2.39996323f * float(k);
      point[size_t(k)] = {std::sqrt((float(k) + 0.5f) / float(ASSM_DISK_SAMPLES)), std::cos(phi), std::sin(phi)};
    }
  }
};
const DiskSpiral kSpiral;

struct EllipseCircle {
  std::array<glm::vec2, ASSM_ELLIPSE_VERTICES> point{};  // (cos a, sin a)
  float scale;  // the regular polygon's area equals the ellipse's
  EllipseCircle() {
    const float N = float(ASSM_ELLIPSE_VERTICES);
    scale = std::sqrt(2.0f * kPi / (N * std::sin(2.0f * kPi / N)));
    for (int i = 0; i < ASSM_ELLIPSE_VERTICES; ++i) {
      const float a = 2.0f * kPi * float(i) / N;
      point[size_t(i)] = {std::cos(a), std::sin(a)};
    }
  }
};
const EllipseCircle kCircle;

// A disk light's projected solid angle where the whole disk is above the
// receiver's horizon: n . F, F = int omega d(omega) its vector irradiance.
// For the disk of radius R about the axis z (the emission direction) and a
// receiver at height h and offset f (|f| = rho) from the axis,
//   F = -pi R^2 / (Q (S + Q)) (2 h f + (S + Q - 2 rho^2) z),
//   S = h^2 + rho^2 + R^2, Q = sqrt((h^2 + (rho - R)^2) (h^2 + (rho + R)^2)),
// the classic disk view factors written without cancellation (on the axis
// F = -pi sin^2(alpha) z). -1 where the disk reaches below the horizon.
double disk_projected_solid_angle(const glm::dvec3& centre, const glm::dvec3& z, double radius, const glm::dvec3& p,
                                  const glm::dvec3& n) {
  const double nz = glm::dot(n, z);
  if (glm::dot(n, centre - p) < radius * glm::length(n - nz * z)) return -1.0;
  const glm::dvec3 w = p - centre;
  const double h = glm::dot(w, z);
  const glm::dvec3 f = w - h * z;
  const double rho2 = glm::dot(f, f), rho = std::sqrt(rho2), r2 = radius * radius, h2 = h * h;
  const double s = h2 + rho2 + r2;
  const double q = std::sqrt((h2 + (rho - radius) * (rho - radius)) * (h2 + (rho + radius) * (rho + radius)));
  const double k = -std::numbers::pi * r2 / (q * (s + q));
  return k * (2.0 * h * glm::dot(n, f) + (s + q - 2.0 * rho2) * nz);
}

// An area light's terms, formed once for the receivers it lights: its
// closed forms, and its polygon's corners relative to a receiver p as
// (centre - p + a[k]) + b[k] in double (lambert_polygon_sums' form): in
// float, centre + u - p loses the light's size to the distance's rounding.
struct AreaLightTerms {
  glm::vec3 centre, direction;
  bool ellipse, disk;
  float half_u, half_v;
  int m = 4;
  std::array<glm::dvec3, ASSM_ELLIPSE_VERTICES> a, b;

  explicit AreaLightTerms(const gpu::LightParams& L)
      : centre(L.position_type),
        direction(L.direction_shape),
        ellipse(int(L.direction_shape.w) == ASSM_SHAPE_ELLIPSE),
        disk(ellipse && L.axis_u.w == L.axis_v.w),
        half_u(L.axis_u.w),
        half_v(L.axis_v.w) {
    const glm::vec3 u = glm::vec3(L.axis_u) * L.axis_u.w, v = glm::vec3(L.axis_v) * L.axis_v.w;
    if (ellipse) {
      // A regular polygon of the ellipse's area (as lighting.glsl).
      const float k = kCircle.scale;
      for (int i = 0; i < ASSM_ELLIPSE_VERTICES; ++i) {
        const glm::vec2 cs = kCircle.point[size_t(i)];
        a[size_t(i)] = glm::dvec3(k * (cs.x * u + cs.y * v));
        b[size_t(i)] = glm::dvec3(0.0);
      }
      m = ASSM_ELLIPSE_VERTICES;
    } else {
      const glm::dvec3 du(u), dv(v);
      a[0] = -du, b[0] = -dv;
      a[1] = du, b[1] = -dv;
      a[2] = du, b[2] = dv;
      a[3] = -du, b[3] = dv;
    }
  }

  // The projected solid angle at (p, n) where a closed form gives it:
  // behind the light, the point limit, a disk above the horizon.
  bool closed_form(const glm::vec3& p, const glm::vec3& n, double& out) const {
    // One-sided emitter: nothing behind the light's plane receives light.
    if (glm::dot(p - centre, direction) <= 0.0f) return out = 0.0, true;
    const glm::dvec3 d = glm::dvec3(centre) - glm::dvec3(p);
    const double dist = glm::length(d);
    if (double(std::max(half_u, half_v)) < ASSM_SMALL_LIGHT_RATIO * dist) {
      // The point limit (ASSM_SMALL_LIGHT_RATIO), as lighting.glsl.
      const double area = double(half_u) * double(half_v) * (ellipse ? std::numbers::pi : 4.0);
      const glm::dvec3 l = d / dist;
      const double cos_r = std::max(glm::dot(glm::dvec3(n), l), 0.0);
      const double cos_l = std::max(-glm::dot(glm::dvec3(direction), l), 0.0);
      out = area * cos_l * cos_r / (dist * dist);
      return true;
    }
    if (disk) {  // exact while above the horizon
      out = disk_projected_solid_angle(glm::dvec3(centre), glm::dvec3(direction), double(half_u), glm::dvec3(p),
                                       glm::dvec3(n));
      if (out >= 0.0) return true;
    }
    return false;
  }

  // The polygon clipped to p's horizon: a receiver that lambert_polygon_sums
  // left NaN (a corner below the horizon).
  double clipped(const glm::vec3& p, const glm::vec3& n) const {
    const glm::dvec3 d = glm::dvec3(centre) - glm::dvec3(p);
    std::array<glm::dvec3, ASSM_ELLIPSE_VERTICES> poly;
    for (size_t k = 0; k < size_t(m); ++k) poly[k] = (d + a[k]) + b[k];
    return polygon_projected_solid_angle(std::span(poly.data(), size_t(m)), glm::dvec3(0.0), glm::dvec3(n));
  }

  // Each receiver's projected solid angle into out[i]: the polygons of
  // those without a closed form summed a vector of receivers at a time.
  void projected_solid_angles(std::span<const glm::vec3> p, std::span<const glm::vec3> n, double* out) const {
    ReceiverLanes lanes;
    std::array<size_t, ReceiverLanes::kCapacity> at;
    const auto sum = [&] {
      lambert_polygon_sums(glm::dvec3(centre), a.data(), b.data(), m, lanes);
      for (int j = 0; j < lanes.n; ++j) {
        const double s = lanes.sum[size_t(j)];
        out[at[size_t(j)]] = s == s ? 0.5 * std::abs(s) : clipped(p[at[size_t(j)]], n[at[size_t(j)]]);
      }
      lanes.n = 0;
    };
    for (size_t i = 0; i < p.size(); ++i) {
      if (closed_form(p[i], n[i], out[i])) continue;
      at[size_t(lanes.n)] = i;
      lanes.push(glm::dvec3(p[i]), glm::dvec3(n[i]));
      if (lanes.full()) sum();
    }
    sum();
  }
};

float smoothstep01(float x) {
  x = std::clamp(x, 0.0f, 1.0f);
  return x * x * (3.0f - 2.0f * x);
}

// Cycles' spot cone: the cosine to the axis, zero outside spot_size / 2,
// times a smoothstep over the blend.
float spot_attenuation(const gpu::LightParams& L, const glm::vec3& to_receiver) {
  const float c = glm::dot(to_receiver, glm::vec3(L.direction_shape));
  const float t = c - L.spot_cos;
  if (t <= 0.0f) return 0.0f;
  return t < L.spot_blend ? c * smoothstep01(t / L.spot_blend) : c;
}

// The disk of radius r through the centre c facing p, as Cycles 3.4 samples
// a point or spot light with a radius (radiance I / (pi r^2)), integrated
// exactly where that can be done: the disk subtends the cone around u (p
// to c) of sin^2 alpha = r^2 / (D^2 + r^2), and while the whole cone is
// above p's horizon (n.u >= sin alpha)
//   point: f = (1 / (pi r^2)) int_cone n.w dw = n.u / (D^2 + r^2);
//   spot, where every direction of the cone is past the spot's blend (its
//   attenuation is then the cosine -a.w): f = (1 / (pi r^2)) int_cone
//   (n.w)(-a.w) dw = -n^T M a / (pi r^2), with the cone's second moment
//   M = P_xx (I - u u^T) + P_zz u u^T, P_zz = 2 pi (1 - cos^3 alpha) / 3,
//   P_xx = pi (2 - 3 cos alpha + cos^3 alpha) / 3, written with
//   1 - cos alpha = sin^2 alpha / (1 + cos alpha) to keep float's digits.
// 0 where the whole cone is outside the spot; -1 where the cone crosses the
// horizon or the spot's blend: the spiral then.
float disk_cone_irradiance(const gpu::LightParams& L, int type, const glm::vec3& c, float r, const glm::vec3& p,
                           const glm::vec3& n) {
  const glm::vec3 d = c - p;
  const float dist2 = std::max(glm::dot(d, d), 1e-12f), cone2 = dist2 + r * r;
  const glm::vec3 u = d / std::sqrt(dist2);
  const float nu = glm::dot(n, u);
  const bool above = nu > 0.0f && nu * nu * cone2 >= r * r;  // cos theta >= sin alpha
  if (type == ASSM_LIGHT_POINT) return above ? nu / cone2 : -1.0f;
  if (type != ASSM_LIGHT_SPOT) return -1.0f;
  const float sin2 = r * r / cone2, cos_a = std::sqrt(dist2 / cone2), sin_a = std::sqrt(sin2);
  const glm::vec3 a(L.direction_shape);
  const float cos_b = -glm::dot(a, u), sin_b = std::sqrt(std::max(1.0f - cos_b * cos_b, 0.0f));
  // A spot whose greatest cosine over the cone, cos(beta - alpha), is at
  // its edge or outside lights no direction of it, above the horizon or not.
  if (cos_b < cos_a && cos_b * cos_a + sin_b * sin_a <= L.spot_cos) return 0.0f;
  // (A cone so narrow that float's sin^2 alpha underflows is the spiral's.)
  if (!above || !(sin2 > 1e-12f)) return -1.0f;
  // The cone's least spot cosine, cos(beta + alpha), past the blend.
  if (!(cos_b * cos_a - sin_b * sin_a >= L.spot_cos + L.spot_blend) || !(cos_b > 0.0f)) return -1.0f;
  const float omc = sin2 / (1.0f + cos_a);  // 1 - cos alpha
  const float au = -cos_b, na = glm::dot(n, a);
  const float pxx = omc * omc * (2.0f + cos_a), pzz = 2.0f * omc * (1.0f + cos_a + cos_a * cos_a);
  return -(pxx * (na - nu * au) + pzz * nu * au) / (3.0f * r * r);
}

}  // namespace

glm::vec3 unshadowed_irradiance(const gpu::LightParams& L, const glm::vec3& p, const glm::vec3& n) {
  const int type = int(L.position_type.w);
  const glm::vec3 e(L.emission);
  if (type == ASSM_LIGHT_AREA) {
    double f = 0.0;
    AreaLightTerms(L).projected_solid_angles(std::span(&p, 1), std::span(&n, 1), &f);
    return e * float(f);
  }
  if (type == ASSM_LIGHT_SUN) return e * std::max(glm::dot(n, -glm::vec3(L.direction_shape)), 0.0f);
  // Point and spot: intensity / d^2 with the receiver's cosine; with a
  // radius, the disk through the centre facing the receiver (as Cycles 3.4
  // samples it): in closed form where disk_cone_irradiance can, else over a
  // fixed spiral of ASSM_DISK_SAMPLES points (a spot's cone is evaluated
  // from each of them).
  const glm::vec3 c(L.position_type);
  const float r = L.emission.w;
  float f = 0.0f;
  if (r > 0.0f) {
    const float closed = disk_cone_irradiance(L, type, c, r, p, n);
    if (closed >= 0.0f) return e * closed;
    const glm::vec3 nd = glm::normalize(p - c);
    const glm::vec3 t1 = glm::normalize(std::abs(nd.x) < 0.9f ? glm::cross(nd, glm::vec3(1, 0, 0))
                                                              : glm::cross(nd, glm::vec3(0, 1, 0)));
    const glm::vec3 t2 = glm::cross(nd, t1);
    for (int k = 0; k < ASSM_DISK_SAMPLES; ++k) {
      const glm::vec3 s = kSpiral.point[size_t(k)];
      const float rho = r * s.x;
      const glm::vec3 d = c + rho * (s.y * t1 + s.z * t2) - p;
      const float dist2 = std::max(glm::dot(d, d), 1e-12f);
      const glm::vec3 l = d / std::sqrt(dist2);
      float g = std::max(glm::dot(n, l), 0.0f) * std::max(glm::dot(nd, -l), 0.0f) / dist2;
      if (type == ASSM_LIGHT_SPOT) g *= spot_attenuation(L, -l);
      f += g;
    }
    f /= float(ASSM_DISK_SAMPLES);
  } else {
    const glm::vec3 d = c - p;
    const float dist2 = std::max(glm::dot(d, d), 1e-12f);
    const glm::vec3 l = d / std::sqrt(dist2);
    f = std::max(glm::dot(n, l), 0.0f) / dist2;
    if (type == ASSM_LIGHT_SPOT) f *= spot_attenuation(L, -l);
  }
  return e * f;
}

void unshadowed_irradiance(const gpu::LightParams& L, std::span<const glm::vec3> p, std::span<const glm::vec3> n,
                           std::span<glm::vec3> e) {
  if (int(L.position_type.w) != ASSM_LIGHT_AREA) {
    for (size_t i = 0; i < p.size(); ++i) e[i] = unshadowed_irradiance(L, p[i], n[i]);
    return;
  }
  std::array<double, ReceiverLanes::kCapacity> f;
  const AreaLightTerms terms(L);
  for (size_t i0 = 0; i0 < p.size(); i0 += f.size()) {
    const size_t count = std::min(f.size(), p.size() - i0);
    terms.projected_solid_angles(p.subspan(i0, count), n.subspan(i0, count), f.data());
    for (size_t i = 0; i < count; ++i) e[i0 + i] = glm::vec3(L.emission) * float(f[i]);
  }
}

}  // namespace assm
