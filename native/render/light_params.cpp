#include "render/light_params.h"

#include "core/light_units.h"

#include <glm/geometric.hpp>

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
      p.spot = glm::vec4(cos_half, (1.0f - cos_half) * light.spot_blend, 0, 0);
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
  p.shadow = glm::vec4(has_map ? 1.0f : 0.0f, frustum.orthographic ? 1.0f : 0.0f,
                       shadow_texel_size(frustum, shadow_map_size, 1.0f),
                       bias_scale);
  // The light in its shadow map's space (section 3: the light plane is z = 0,
  // the centre at the origin) for the soft methods.
  if (light.type == LightType::Area) {
    const glm::vec3 u = glm::vec3(p.axis_u) * p.axis_u.w, v = glm::vec3(p.axis_v) * p.axis_v.w;
    const bool round = p.direction_shape.w == float(ASSM_SHAPE_ELLIPSE);
    const int n = round ? ASSM_ELLIPSE_VERTICES : 4;
    const double k = round ? std::sqrt(2.0 * std::numbers::pi / (n * std::sin(2.0 * std::numbers::pi / n))) : 1.0;
    for (int i = 0; i < n; ++i) {
      glm::vec3 corner;
      if (round) {
        const double a = 2.0 * std::numbers::pi * i / n;
        corner = centre + float(k * std::cos(a)) * u + float(k * std::sin(a)) * v;
      } else {
        const float su = (i == 1 || i == 2) ? 1.0f : -1.0f, sv = i >= 2 ? 1.0f : -1.0f;
        corner = centre + su * u + sv * v;
      }
      const glm::vec2 ls(frustum.view * glm::vec4(corner, 1.0f));
      glm::vec4& slot = p.polygon[i / 2];
      if (i % 2 == 0) {
        slot.x = ls.x;
        slot.y = ls.y;
      } else {
        slot.z = ls.x;
        slot.w = ls.y;
      }
    }
    p.soft = glm::vec4(float(n), p.axis_u.w * (round ? float(k) : 1.0f), p.axis_v.w * (round ? float(k) : 1.0f),
                       frustum.half_extent);
  }
  p.soft_params = glm::vec4(contour_t, float(integral), float(shadow_map_size), bias_scale);
  return p;
}

LightShape light_shape(const gpu::LightParams& p) {
  LightShape s;
  const int n = int(p.soft.x);
  for (int i = 0; i < n; ++i) {
    const glm::vec4& slot = p.polygon[i / 2];
    s.polygon.emplace_back(i % 2 == 0 ? slot.x : slot.z, i % 2 == 0 ? slot.y : slot.w);
  }
  s.half_extent = {p.soft.y, p.soft.z};
  return s;
}

}  // namespace assm::render
