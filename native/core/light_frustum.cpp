#include "core/light_frustum.h"

#include "shaders/gpu_types.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>
#include <glm/vector_relational.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace assm {
namespace {

// The widest spot cone a map is fitted to (radians; its tan is then 8).
constexpr float kWidestSpot = 2.9f;

// The tan of the half angle of the cone a spot's map is fitted to.
float spot_frustum_tan(const Light& spot) { return std::tan(0.5f * std::min(spot.spot_size, kWidestSpot)); }

// Orthonormal light frame from the light's matrix: -Z is where it shines.
glm::mat4 light_frame(const glm::mat4& world) {
  const glm::vec3 origin(world[3]);
  glm::vec3 z = glm::normalize(glm::vec3(world[2]));
  glm::vec3 x = glm::vec3(world[0]);
  x = x - glm::dot(x, z) * z;
  if (glm::length(x) < 1e-6f) x = std::abs(z.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  x = glm::normalize(x - glm::dot(x, z) * z);
  const glm::vec3 y = glm::cross(z, x);
  glm::mat4 f(1.0f);
  f[0] = glm::vec4(x, 0);
  f[1] = glm::vec4(y, 0);
  f[2] = glm::vec4(z, 0);
  f[3] = glm::vec4(origin, 1);
  return f;
}

glm::mat4 look_along(const glm::vec3& origin, const glm::vec3& dir) {
  const glm::vec3 up = std::abs(dir.z) < 0.99f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
  return glm::lookAt(origin, origin + dir, up);
}

void corners(const Bounds& b, glm::vec3 out[8]) {
  for (int c = 0; c < 8; ++c)
    out[c] = glm::vec3((c & 1) ? b.hi.x : b.lo.x, (c & 2) ? b.hi.y : b.lo.y, (c & 4) ? b.hi.z : b.lo.z);
}

ShadowFrustum perspective(const glm::mat4& view, const Bounds& b, float max_tan) {
  ShadowFrustum f;
  f.view = view;
  glm::vec3 c[8];
  corners(b, c);
  float z_far = 0.0f;
  for (const glm::vec3& w : c) z_far = std::max(z_far, -(view * glm::vec4(w, 1)).z);
  if (!(z_far > 0.0f)) return f;  // the whole scene is behind the light
  z_far *= 1.01f;
  const float z_near = z_far * 1e-3f;
  float t = 0.0f;
  for (const glm::vec3& w : c) {
    const glm::vec3 l(view * glm::vec4(w, 1));
    const float z = std::max(-l.z, z_near);
    t = std::max({t, std::abs(l.x) / z, std::abs(l.y) / z});
  }
  t = std::clamp(t * 1.01f, 1e-3f, max_tan);
  f.valid = true;
  f.z_near = z_near;
  f.z_far = z_far;
  f.half_extent = t;
  f.projection = glm::frustum(-t * z_near, t * z_near, -t * z_near, t * z_near, z_near, z_far);
  return f;
}

}  // namespace

Bounds visible_bounds(const Camera& camera, const Bounds& b) {
  // The camera frustum's box (its 8 corners back from NDC), cut by the scene's.
  const glm::mat4 inv = glm::inverse(camera.projection * camera.view);
  Bounds f;
  for (int k = 0; k < 8; ++k) {
    const glm::vec4 ndc((k & 1) ? 1.0f : -1.0f, (k & 2) ? 1.0f : -1.0f, (k & 4) ? 1.0f : -1.0f, 1.0f);
    const glm::vec4 w = inv * ndc;
    if (!(std::abs(w.w) > 1e-20f)) return b;
    f.extend(glm::vec3(w) / w.w);
  }
  Bounds out;
  out.lo = glm::max(f.lo, b.lo);
  out.hi = glm::min(f.hi, b.hi);
  if (glm::any(glm::greaterThan(out.lo, out.hi))) return {};
  return out;
}

ShadowFrustum fit_shadow_frustum(const Light& light, const Bounds& b, const Camera* camera) {
  if (b.empty()) return {};
  switch (light.type) {
    case LightType::Area:
      return perspective(glm::inverse(light_frame(light.world)), b, kMaxShadowTan);
    case LightType::Spot: {
      const float t = spot_frustum_tan(light);
      return perspective(glm::inverse(light_frame(light.world)), b, std::min(t, kMaxShadowTan));
    }
    case LightType::Point: {
      // One map aimed at the scene: the single-frustum fit that
      // shadow_views() replaces with cube faces for point lights.
      const glm::vec3 pos(light.world[3]);
      glm::vec3 dir = b.centre() - pos;
      if (glm::length(dir) < 1e-6f * (1.0f + b.radius())) dir = -glm::vec3(light.world[2]);
      return perspective(look_along(pos, glm::normalize(dir)), b, kMaxShadowTan);
    }
    case LightType::Sun: {
      const glm::vec3 dir = -glm::normalize(glm::vec3(light.world[2]));
      const float r = std::max(b.radius(), 1e-3f) * 1.01f;
      ShadowFrustum f;
      f.valid = true;
      f.orthographic = true;
      f.view = look_along(b.centre() - 2.0f * r * dir, dir);
      f.z_near = r;  // the box's nearest point is 2r - r away
      f.z_far = 3.0f * r;
      // Across the sun's direction the map covers what the camera sees of
      // the scene (the receivers), the depth range the whole scene (every
      // occluder between them and the sun).
      float half = r;
      if (camera) {
        const Bounds seen = visible_bounds(*camera, b);
        if (!seen.empty()) {
          glm::vec3 c[8];
          corners(seen, c);
          glm::vec2 lo(1e30f), hi(-1e30f);
          for (const glm::vec3& w : c) {
            const glm::vec2 l(f.view * glm::vec4(w, 1.0f));
            lo = glm::min(lo, l);
            hi = glm::max(hi, l);
          }
          const glm::vec2 mid = 0.5f * (lo + hi);
          half = std::clamp(0.5f * std::max(hi.x - lo.x, hi.y - lo.y) * 1.01f, 1e-3f, r);
          f.view = glm::translate(glm::mat4(1.0f), glm::vec3(-mid, 0.0f)) * f.view;
        }
      }
      f.half_extent = half;
      f.projection = glm::ortho(-half, half, -half, half, 0.5f * r, 3.5f * r);
      return f;
    }
  }
  return {};
}

std::vector<ShadowFrustum> shadow_views(const Light& light, const Bounds& b, const Camera* camera) {
  if (light.type != LightType::Point) {
    ShadowFrustum f = fit_shadow_frustum(light, b, camera);
    return f.valid ? std::vector<ShadowFrustum>{f} : std::vector<ShadowFrustum>{};
  }
  std::vector<ShadowFrustum> views;
  if (b.empty()) return views;
  const glm::vec3 pos(light.world[3]);
  // Face axes and up vectors of the usual cube-map convention.
  const glm::vec3 axis[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  const glm::vec3 up[6] = {{0, -1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, {0, -1, 0}, {0, -1, 0}};
  for (int face = 0; face < 6; ++face) {
    const glm::mat4 view = glm::lookAt(pos, pos + axis[face], up[face]);
    ShadowFrustum f = perspective(view, b, kMaxShadowTan);
    if (!f.valid) continue;
    const float t = ASSM_CUBE_FACE_TAN;
    f.half_extent = t;
    f.projection = glm::frustum(-t * f.z_near, t * f.z_near, -t * f.z_near, t * f.z_near, f.z_near, f.z_far);
    f.cube_face = face;
    views.push_back(f);
  }
  return views;
}

void add_rim_view(std::vector<ShadowFrustum>& views, const ShadowFrustum& scene_fit, const Light& light,
                  float receivers_tan) {
  if (views.size() != 1 || views[0].cube_face >= 0 || views[0].orthographic || !views[0].valid) return;
  if (light.type != LightType::Area && light.type != LightType::Spot) return;
  // A spot lights nothing outside its cone.
  if (light.type == LightType::Spot) receivers_tan = std::min(receivers_tan, spot_frustum_tan(light));
  ShadowFrustum& centre = views[0];
  if (!(receivers_tan > centre.half_extent)) return;
  const float seam = centre.half_extent / float(ASSM_CUBE_FACE_TAN);
  ShadowFrustum rim = scene_fit;
  rim.view = centre.view;
  // Its full width, whatever the receivers need: an occluder near the light
  // plane projects far (eq. (1)'s kernel grows as 1 / z_min), so a kernel
  // near the receivers' edge reaches well past it.
  const float t = float(ASSM_RIM_SHADOW_TAN);
  rim.half_extent = t;
  rim.projection = glm::frustum(-t * rim.z_near, t * rim.z_near, -t * rim.z_near, t * rim.z_near, rim.z_near, rim.z_far);
  centre.owns_to = seam;
  rim.owns_from = seam;
  views.push_back(rim);
}

float bounds_tan(const ShadowFrustum& f, const Bounds& b) {
  if (b.empty()) return 0.0f;
  glm::vec3 c[8];
  corners(b, c);
  float t = 0.0f;
  for (const glm::vec3& w : c) {
    const glm::vec3 l(f.view * glm::vec4(w, 1));
    if (!(-l.z > f.z_near)) return std::numeric_limits<float>::infinity();
    t = std::max({t, std::abs(l.x) / -l.z, std::abs(l.y) / -l.z});
  }
  return t;
}

float shadow_texel_size(const ShadowFrustum& f, int resolution, float z) {
  const float r = float(std::max(resolution, 1));
  return f.orthographic ? 2.0f * f.half_extent / r : 2.0f * f.half_extent * z / r;
}

}  // namespace assm
