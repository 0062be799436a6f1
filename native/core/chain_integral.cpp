#include "core/chain_integral.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace assm {
namespace {

double cross2(const glm::dvec2& u, const glm::dvec2& v) { return u.x * v.y - u.y * v.x; }

}  // namespace

ChainIntegral::ChainIntegral(std::span<const glm::dvec2> light, const LightPlaneMeasure& measure)
    : light_(light), measure_(measure) {
  const size_t n = light.size();
  if (n < 3 || n > kMaxCorners) return;
  if (measure.integral == Integral::Weighted)
    for (const glm::dvec2& c : light)
      if (!(glm::dot(measure.normal, glm::dvec3(c, 0.0) - measure.receiver) > 0.0)) return;  // below the horizon
  for (size_t k = 0; k < n; ++k) border_[k + 1] = border_[k] + term(light[k], light[(k + 1) % n]);
  usable_ = true;
}

double ChainIntegral::term(const glm::dvec2& u, const glm::dvec2& v) const {
  if (measure_.integral == Integral::Area) return 0.5 * cross2(u, v);
  // Lambert's term of the edge seen from the receiver: the angle it
  // subtends times the cosine of its plane's normal with the receiver's
  // (LightPlaneMeasure's, without normalising: neither depends on lengths).
  const glm::dvec3 a = glm::dvec3(u, 0.0) - measure_.receiver, b = glm::dvec3(v, 0.0) - measure_.receiver;
  const glm::dvec3 c = glm::cross(a, b);
  const double len = glm::length(c);
  if (!(len > 1e-300)) return 0.0;
  return 0.5 * std::atan2(len, glm::dot(a, b)) * glm::dot(measure_.normal, c) / len;
}

bool ChainIntegral::inside(const glm::dvec2& x) const {
  const size_t n = light_.size();
  for (size_t k = 0; k < n; ++k)
    if (cross2(light_[(k + 1) % n] - light_[k], x - light_[k]) < 0.0) return false;
  return true;
}

int ChainIntegral::sector(const glm::dvec2& x) const {
  const size_t n = light_.size();
  for (size_t k = 0; k < n; ++k)
    if (cross2(light_[k], x) >= 0.0 && cross2(light_[(k + 1) % n], x) < 0.0) return int(k);
  return 0;  // x at the centre: any sector (its terms vanish)
}

double ChainIntegral::g(const glm::dvec2& x, int k) const {
  const glm::dvec2 c = light_[size_t(k)], e = light_[(size_t(k) + 1) % light_.size()] - c;
  const double den = cross2(x, e);
  const glm::dvec2 border = std::abs(den) > 1e-300 ? x * (cross2(c, e) / den) : c;  // B_x
  return term(x, border) - border_[size_t(k)] - term(c, border);
}

double ChainIntegral::edge(const glm::dvec2& a, const glm::dvec2& b, bool a_end, bool b_end) const {
  const bool ia = inside(a), ib = inside(b);
  glm::dvec2 u = a, v = b;
  if (!ia || !ib) {
    // The part of the edge inside the light (Cyrus-Beck); an end point
    // inside stays itself, so that its neighbour's G still cancels.
    const glm::dvec2 d = b - a;
    double t0 = 0.0, t1 = 1.0;
    const size_t n = light_.size();
    for (size_t k = 0; k < n; ++k) {
      const glm::dvec2 c = light_[k], e = light_[(k + 1) % n] - c;
      const double fa = cross2(e, a - c), fd = cross2(e, d);
      if (fd == 0.0) {
        if (fa < 0.0 && !ia && !ib) return 0.0;  // parallel, outside
        continue;
      }
      const double t = -fa / fd;
      if (fd > 0.0) t0 = std::max(t0, t);
      else t1 = std::min(t1, t);
    }
    if (!ia && !ib) {
      if (!(t0 < t1)) return 0.0;  // misses the light
      u = a + t0 * d;
      v = a + t1 * d;
    } else if (ia) {
      v = a + std::clamp(t1, 0.0, 1.0) * d;
    } else {
      u = a + std::clamp(t0, 0.0, 1.0) * d;
    }
  }
  const int ku = sector(u), kv = sector(v);
  double sum = term(u, v);
  if (ku != kv) {
    // The wedge's border crosses corner 0's ray when it runs from a later
    // sector to an earlier one; for an edge in line with the centre the
    // sign of the sweep is rounding, and the sectors' order decides.
    const int n = int(light_.size());
    const double sweep = cross2(u, v);
    const bool ccw = std::abs(sweep) > 1e-12 * glm::length(u) * glm::length(v) ? sweep > 0.0
                                                                              : (kv - ku + n) % n == 1;
    if (ccw && kv < ku) sum -= border_[size_t(n)];
    if (!ccw && kv > ku) sum += border_[size_t(n)];
  }
  if (!ib || b_end) sum += g(v, kv);
  if (!ia || a_end) sum -= g(u, ku);
  return sum;
}

}  // namespace assm
