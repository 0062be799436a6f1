#pragma once
// Splitting an area light into smaller ones (paper section 8): "for simple
// scenes, this approximation [the single light sample of one shadow map
// per light] can be reduced by splitting the light sources into multiple
// smaller ones". Each part gets its own shadow map, seen from its own
// centre; their shaded contributions add up to the light's.
#include "core/light_frustum.h"
#include "core/scene.h"

#include <vector>

namespace assm {

// Largest split per axis (so at most 16 parts per light).
inline constexpr int kMaxLightSplit = 4;
// The automatic split aims at parts that subtend at most this angle
// (radians, as size over distance) from the nearest occluder.
inline constexpr float kSplitAngle = 1.0f;
// and stops at 3 x 3: every part costs a shadow map, its HSM and a
// visibility pass, and the single-sample error falls more slowly than the
// cost grows past it (docs/algorithm.md, section 8). light_split 4 asks
// for more.
inline constexpr int kMaxAutomaticSplit = 3;

// The nx x ny rectangles tiling a square or rectangular area light, with its
// radiance (power split by area), colour, orientation and flags; the light
// itself for other lights or nx = ny = 1.
std::vector<Light> split_area_light(const Light& light, int nx, int ny);

// Whether `light` can be split (square and rectangular area lights).
bool can_split(const Light& light);

// Parts per axis for the automatic split: each part's side over the depth
// of the nearest caster in the map `f` (core/shadow_fit.h) at most
// kSplitAngle, capped at kMaxAutomaticSplit; 1 for lights that cannot split.
glm::ivec2 automatic_split(const Light& light, const ShadowFrustum& f, const Scene& scene);

}  // namespace assm
