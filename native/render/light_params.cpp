#include "render/light_params.h"

#include "core/light_units.h"
#include "core/lighting.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace assm::render {

gpu::LightParams make_light_params(const Light& light, const ShadowFrustum& frustum,
                                   bool shadowed, int shadow_map_size, float bias_scale,
                                   float contour_t, int integral) {
  gpu::LightParams p{};
  const glm::vec3 centre(light.world[3]);
  const glm::vec3 ax = glm::normalize(glm::vec3(light.world[0]));
  const glm::vec3 ay = glm::normalize(glm::vec3(light.world[1]));
  const glm::vec3 dir = -glm::normalize(glm::vec3(light.world[2]));
  p.position_type = glm::vec4(centre, float(static_cast<uint32_t>(light.type)));
  p.direction_shape = glm::vec4(dir, 0.0f);
  double scale = 0.0;
  switch (light.type) {
    case LightType::Area: {
      const glm::vec2 e = area_light_extent(light);
      p.axis_u = glm::vec4(ax, 0.5f * e.x);
      p.axis_v = glm::vec4(ay, 0.5f * e.y);
      const bool round = light.shape == AreaShape::Disk || light.shape == AreaShape::Ellipse;
      p.direction_shape.w = float(round ? ASSM_SHAPE_ELLIPSE : ASSM_SHAPE_RECTANGLE);
      scale = area_light_radiance(light.power, area_light_area(light));
      break;
    }
    case LightType::Spot: {
      const float cos_half = std::cos(0.5f * light.spot_size);
      p.spot_cos = cos_half;
      p.spot_blend = (1.0f - cos_half) * light.spot_blend;
      scale = point_light_intensity(light.power);
      break;
    }
    case LightType::Point:
      scale = point_light_intensity(light.power);
      break;
    case LightType::Sun:
      scale = sun_irradiance(light.power);
      break;
  }
  p.emission = glm::vec4(light.color * float(scale), light.radius);
  const bool has_map = shadowed && frustum.valid;
  p.shadow_view = frustum.view;
  p.shadow_view_proj = frustum.projection * frustum.view;
  p.shadowed = has_map ? 1.0f : 0.0f;
  p.orthographic = frustum.orthographic ? 1.0f : 0.0f;
  p.texel_scale = shadow_texel_size(frustum, shadow_map_size, 1.0f);
  p.slope_bias = bias_scale;
  // The light in its back-projection plane (section 4.2): for area lights
  // the light's own plane in the shadow map's space (z = 0, the centre at
  // the origin); for point and spot lights the disk through the centre that
  // faces each receiver, for the sun its disk of directions at unit
  // distance (both rotation invariant, so one polygon serves every
  // receiver; the shaders set up the plane per receiver). Round lights are
  // regular polygons of the same area.
  const int n = light.type == LightType::Area && light.shape != AreaShape::Disk &&
                        light.shape != AreaShape::Ellipse ? 4 : ASSM_ELLIPSE_VERTICES;
  const double k = n == 4 ? 1.0 : std::sqrt(2.0 * std::numbers::pi / (n * std::sin(2.0 * std::numbers::pi / n)));
  glm::vec2 half(0.0f);
  for (int i = 0; i < n; ++i) {
    glm::vec2 ls;
    const double a = 2.0 * std::numbers::pi * i / n;
    if (light.type == LightType::Area) {
      const glm::vec3 u = glm::vec3(p.axis_u) * p.axis_u.w, v = glm::vec3(p.axis_v) * p.axis_v.w;
      glm::vec3 corner;
      if (n == 4) {
        const float su = (i == 1 || i == 2) ? 1.0f : -1.0f, sv = i >= 2 ? 1.0f : -1.0f;
        corner = centre + su * u + sv * v;
      } else {
        corner = centre + float(k * std::cos(a)) * u + float(k * std::sin(a)) * v;
      }
      ls = glm::vec2(frustum.view * glm::vec4(corner, 1.0f));
      half = glm::vec2(p.axis_u.w, p.axis_v.w) * float(k);
    } else {
      const double r = soft_light_radius(light);
      ls = glm::vec2(float(k * r * std::cos(a)), float(k * r * std::sin(a)));
      half = glm::vec2(float(k * r));
    }
    glm::vec4& slot = p.polygon[i / 2];
    if (i % 2 == 0) {
      slot.x = ls.x;
      slot.y = ls.y;
    } else {
      slot.z = ls.x;
      slot.w = ls.y;
    }
  }
  // Round lights' soft shadows use the exact ellipse (round_axes), its
  // semi-axes also bounding the kernel of eq. (1).
  const bool round = n != 4;
  if (round) half /= float(k);
  p.vertex_count = float(n);
  p.half_x = half.x;
  p.half_y = half.y;
  p.frustum_tan = frustum.half_extent;
  const int plane = light.type == LightType::Area  ? ASSM_PLANE_AREA
                    : light.type == LightType::Sun ? ASSM_PLANE_SUN
                                                   : ASSM_PLANE_SPHERE;
  p.plane_kind = float(plane);
  p.cube_face = float(frustum.cube_face);
  p.round_axes = round ? half : glm::vec2(0.0f);
  p.contour_t = contour_t;
  p.integral = float(integral);
  p.map_resolution = float(shadow_map_size);
  p.bias_scale = bias_scale;
  p.coverage_from = frustum.owns_from;
  p.coverage_to = frustum.owns_to;
  return p;
}

double soft_light_radius(const Light& light) {
  switch (light.type) {
    case LightType::Area: return 0.5 * std::max(light.size, light.size_y);
    case LightType::Point:
    case LightType::Spot: return light.radius;
    case LightType::Sun: return std::tan(0.5 * double(shadow_sun_angle(light)));
  }
  return 0.0;
}

float shadow_sun_angle(const Light& light) { return std::min(light.angle, kMaxSunAngle); }

glm::vec2 occluder_extent(const Light& light) {
  if (light.type == LightType::Area) return 0.5f * area_light_extent(light);
  return glm::vec2(float(soft_light_radius(light)));
}

bool has_soft_shadows(const Light& light) {
  if (light.type == LightType::Area) {
    const glm::vec2 e = area_light_extent(light);
    return e.x > 0.0f && e.y > 0.0f;
  }
  return soft_light_radius(light) > 1e-7;
}

LightShape light_shape(const gpu::LightParams& p) {
  LightShape s;
  const int n = int(p.vertex_count);
  for (int i = 0; i < n; ++i) {
    const glm::vec4& slot = p.polygon[i / 2];
    s.polygon.emplace_back(i % 2 == 0 ? slot.x : slot.z, i % 2 == 0 ? slot.y : slot.w);
  }
  s.half_extent = {p.half_x, p.half_y};
  s.plane = int(p.plane_kind);
  s.round_axes = p.round_axes;
  return s;
}

Receiver light_space_receiver(const gpu::LightParams& p, const glm::vec3& world, const glm::vec3& normal,
                              const glm::vec3& facet) {
  Receiver r;
  r.p = glm::dvec3(p.shadow_view * glm::vec4(world, 1.0f));
  r.n = glm::normalize(glm::dvec3(glm::mat3(p.shadow_view) * normal));
  // Only the irradiance measure clips the light to the facet's plane, so
  // only there does the facet decide what occludes (Receiver::facet).
  if (facet != normal && facet != glm::vec3(0.0f) && int(p.integral) == ASSM_INTEGRAL_WEIGHTED)
    r.facet = glm::normalize(glm::dvec3(glm::mat3(p.shadow_view) * facet));
  const bool ortho = p.orthographic > 0.0f;
  r.bias = soft_shadow_bias(p.bias_scale, p.frustum_tan, int(p.map_resolution), ortho ? 1.0 : std::max(-r.p.z, 0.0));
  r.set_light_plane(int(p.plane_kind));
  return r;
}

bool map_owns(const gpu::LightParams& p, const glm::vec3& x) {
  const int face = int(p.cube_face);
  if (face < 0) {
    if (!(p.coverage_to < float(ASSM_COVERAGE_ALL))) return true;
    // A centre map or its rim: by the image coordinate (a receiver behind
    // the light plane, unlit, to the centre).
    const glm::vec3 q(p.shadow_view * glm::vec4(x, 1.0f));
    const float m = -q.z > 0.0f ? std::max(std::abs(q.x), std::abs(q.y)) / -q.z : 0.0f;
    return m >= p.coverage_from && m < p.coverage_to;
  }
  const glm::vec3 d = x - glm::vec3(p.position_type), a = glm::abs(d);
  const int owner = a.x >= a.y && a.x >= a.z ? (d.x >= 0.0f ? 0 : 1)
                    : a.y >= a.z             ? (d.y >= 0.0f ? 2 : 3)
                                             : (d.z >= 0.0f ? 4 : 5);
  return owner == face;
}

bool map_shares_receivers(const gpu::LightParams& p) {
  return int(p.cube_face) >= 0 || p.coverage_from > 0.0f || p.coverage_to < float(ASSM_COVERAGE_ALL);
}

bool map_covers(const gpu::LightParams& p, const glm::vec3& x) {
  const glm::vec4 c = p.shadow_view_proj * glm::vec4(x, 1.0f);
  return c.w > 0.0f && std::abs(c.x) <= c.w && std::abs(c.y) <= c.w && std::abs(c.z) <= c.w;
}

float uncovered_visibility(const gpu::LightParams& p, const glm::vec3& x, const glm::vec3& n) {
  // Outside a spot's cone only the blur of its edge by the light's disk
  // reaches (as Cycles samples it): no map covers that, nor hides it.
  if (int(p.position_type.w) == ASSM_LIGHT_SPOT &&
      glm::dot(glm::normalize(x - glm::vec3(p.position_type)), glm::vec3(p.direction_shape)) <= p.spot_cos)
    return 1.0f;
  const glm::vec3 e = unshadowed_irradiance(p, x, n);
  return e.x + e.y + e.z > 0.0f ? 0.0f : 1.0f;
}

}  // namespace assm::render
