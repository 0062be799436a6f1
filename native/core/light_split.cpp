#include "core/light_split.h"

#include "core/shadow_fit.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace assm {

bool can_split(const Light& light) {
  return light.type == LightType::Area && (light.shape == AreaShape::Square || light.shape == AreaShape::Rectangle);
}

std::vector<Light> split_area_light(const Light& light, int nx, int ny) {
  nx = std::clamp(nx, 1, kMaxLightSplit);
  ny = std::clamp(ny, 1, kMaxLightSplit);
  if (!can_split(light) || nx * ny == 1) return {light};
  // Sizes in the light's own (unscaled) axes: the object's scale applies to
  // the parts through the same matrix.
  const float sx = light.size, sy = light.shape == AreaShape::Square ? light.size : light.size_y;
  std::vector<Light> parts;
  parts.reserve(size_t(nx * ny));
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      Light p = light;
      p.shape = AreaShape::Rectangle;
      p.size = sx / float(nx);
      p.size_y = sy / float(ny);
      p.power = light.power / float(nx * ny);  // the same radiance
      const glm::vec3 offset(((float(i) + 0.5f) / float(nx) - 0.5f) * sx, ((float(j) + 0.5f) / float(ny) - 0.5f) * sy, 0.0f);
      p.world = glm::translate(light.world, offset);
      parts.push_back(p);
    }
  return parts;
}

glm::ivec2 automatic_split(const Light& light, const ShadowFrustum& f, const Scene& scene) {
  if (!can_split(light) || !f.valid || f.orthographic) return {1, 1};
  const glm::vec2 window(f.half_extent);
  float z = std::numeric_limits<float>::infinity();
  for (const Instance& inst : scene.instances())
    if (inst.cast_shadow)
      z = std::min(z, nearest_depth_in_window(f.view * inst.world, scene.mesh(inst.mesh).bounds, -window, window,
                                              false, f.z_near, f.z_far));
  if (!(z < f.z_far)) return {1, 1};  // nothing in front of the light
  const glm::vec2 e = area_light_extent(light);
  const auto parts = [&](float side) {
    return std::clamp(int(std::ceil(side / (kSplitAngle * std::max(z, f.z_near)) - 1e-4f)), 1, kMaxAutomaticSplit);
  };
  return {parts(e.x), parts(e.y)};
}

}  // namespace assm
