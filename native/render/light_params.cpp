#include "render/light_params.h"

#include "core/light_units.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace assm::render {

gpu::LightParams make_light_params(const Light& light, const ShadowFrustum& frustum,
                                   bool shadowed, int shadow_map_size, float bias_scale) {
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
  return p;
}

}  // namespace assm::render
