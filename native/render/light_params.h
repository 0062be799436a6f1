#pragma once
// Translates a core Light (Blender units) into the GPU's LightParams:
// emitted radiance / intensity / irradiance as Cycles computes it
// (core/light_units.h) and the shadow frustum (core/light_frustum.h).
#include "core/light_frustum.h"
#include "core/scene.h"
#include "shaders/gpu_types.h"

namespace assm::render {

gpu::LightParams make_light_params(const Light& light, const ShadowFrustum& frustum,
                                   bool shadowed, int shadow_map_size, float bias_scale);

}  // namespace assm::render
