#pragma once
// Lambert's polygon formula summed over a polygon's edges in SIMD: for edge
// i from a to b (relative to the receiver), s = |a x b|, c = a . b and
// w = n . (a x b), the term is atan2(s, c) / s * w (the edge's angle times
// the cosine of its plane's normal, without normalising either vector).
// The shading's polygons and the light's measure on the contour walk's light
// plane subtend wide angles, where libm's atan2 was most of their cost; the
// edges of one polygon go through Highway's atan a vector at a time (3 ulp,
// dispatched at run time to the widest target the CPU has; the last bits
// follow the target's fused multiply-adds, and nothing is decided on them:
// these sums are irradiances, continuous in the scene). The contour's own
// edges subtend about a texel and keep angle_over_sine_squared's series.
#include <glm/vec3.hpp>

#include <array>

namespace assm {

// Room for a polygon of kMaxLambertEdges edges, rounded up to whole vectors.
// The largest is LightPlaneMeasure's clipped round light (radial_integration.cpp).
inline constexpr int kMaxLambertEdges = 128;
inline constexpr int kLambertLanes = 4;

struct LambertEdges {
  alignas(32) std::array<double, kMaxLambertEdges> s, c, w;
  int n = 0;

  // Adds the edge from a to b; an edge in line with the receiver adds nothing.
  void push(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& normal);
};

// sum_i atan2(s_i, c_i) / s_i * w_i over the edges pushed.
double lambert_sum(LambertEdges& edges);

// The same over the n edges v[i] -> v[i + 1] of a closed polygon (relative
// to the receiver), v[n] = v[0] and kLambertLanes vertices after it
// readable: each edge's s, c and w computed a vector of edges at a time, to
// the bit as push() does, then summed as lambert_sum does (a round light's
// 64 chords were mostly push()'s square roots and cross products). False,
// with nothing summed, where an edge is in line with the receiver: push()
// would leave it out, and the caller pushes the edges then.
bool lambert_polygon_sum(const glm::dvec3* v, int n, const glm::dvec3& normal, double& sum);

// Lambert terms of light-plane edges u -> v (z = 0) seen from a receiver,
// gathered and summed a vector at a time: each is
// weight atan2(|a x b|, a . b) / |a x b| (n . (a x b)), a = (u, 0) - receiver,
// b = (v, 0) - receiver (0 where a x b is 0). The contour walk's chain sums
// (core/chain_integral.h) add their terms here instead of one at a time.
struct LambertTerms {
  static constexpr int kCapacity = 64;
  alignas(32) std::array<double, kCapacity + kLambertLanes> ux, uy, vx, vy, weight;  // only [0, n) is read
  int n = 0;
  double total = 0.0;  // the summed terms, and what callers add directly
  glm::dvec3 receiver{0.0}, normal{0.0, 0.0, 1.0};

  LambertTerms() = default;
  LambertTerms(const glm::dvec3& at, const glm::dvec3& towards) : receiver(at), normal(towards) {}

  void push(double ax, double ay, double bx, double by, double w) {
    if (n == kCapacity) flush();
    ux[size_t(n)] = ax, uy[size_t(n)] = ay, vx[size_t(n)] = bx, vy[size_t(n)] = by, weight[size_t(n)] = w;
    ++n;
  }
  void flush();  // sums the gathered terms into total
  // Each gathered term on its own into out[0, n) (out: room for n rounded
  // up to whole vectors), summing nothing.
  void each(double* out);
  double sum() {
    flush();
    return total;
  }
};

// One polygon's Lambert sums from many receivers, a receiver per SIMD lane
// (the CPU shading's area light from every pixel: one polygon of a few
// corners filled too few lanes for the per-pixel work around it to pay).
// Receiver i sees corner k at (d_i + a[k]) + b[k], d_i = centre - p_i (the
// corners relative to p in double, as lighting.cpp forms them), with
// normal n_i; its sum is lambert_polygon_sum's over the edges k -> k + 1
// (an edge in line with the receiver left out), summed edge by edge, where
// every corner is above its horizon (n_i . corner >= 0), and NaN where one
// is not (or a term is NaN): the caller clips that receiver's polygon.
struct ReceiverLanes {
  static constexpr int kCapacity = 64;
  alignas(64) std::array<double, kCapacity> px, py, pz, nx, ny, nz, sum;
  int n = 0;

  bool full() const { return n == kCapacity; }
  void push(const glm::dvec3& p, const glm::dvec3& normal) {
    px[size_t(n)] = p.x, py[size_t(n)] = p.y, pz[size_t(n)] = p.z;
    nx[size_t(n)] = normal.x, ny[size_t(n)] = normal.y, nz[size_t(n)] = normal.z;
    ++n;
  }
};
void lambert_polygon_sums(const glm::dvec3& centre, const glm::dvec3* a, const glm::dvec3* b, int m,
                          ReceiverLanes& receivers);

// Whether every vertex v[0..n) lies on the positive side of the plane
// through the origin with normal n (glm::dot(n, v) >= 0, to the bit), with
// the same readable tail as lambert_polygon_sum.
bool all_above(const glm::dvec3* v, int n, const glm::dvec3& normal);

}  // namespace assm
