#pragma once
// Unshadowed irradiance of one light at a receiver: the CPU twin of
// native/shaders/lighting.glsl (keep the two in step), for the CPU backend's
// shading. Area lights use Lambert's polygon formula clipped to the
// receiver's horizon (core/polygon_irradiance.h).
#include "shaders/gpu_types.h"

#include <glm/vec3.hpp>

#include <span>

namespace assm {

// RGB irradiance (W/m^2) from the light `L` at world point p with unit
// normal n, ignoring occlusion.
glm::vec3 unshadowed_irradiance(const gpu::LightParams& L, const glm::vec3& p, const glm::vec3& n);
// The same at receivers (p[i], n[i]) into e[i], to the bit: an area light's
// polygons are summed a SIMD vector of receivers at a time
// (lambert_polygon_sums), as the CPU shading's pixels need.
void unshadowed_irradiance(const gpu::LightParams& L, std::span<const glm::vec3> p, std::span<const glm::vec3> n,
                           std::span<glm::vec3> e);

// The luminance weights the Visibility pass uses (Rec. 709).
inline float luminance(const glm::vec3& c) { return c.x * 0.2126f + c.y * 0.7152f + c.z * 0.0722f; }

}  // namespace assm
