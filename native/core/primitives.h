#pragma once
// Procedural meshes for tests and benchmarks (scenes with known answers).
#include "core/scene.h"

namespace assm {

// A square of side `side` in the plane z = height, centred at (cx, cy),
// facing +Z.
Mesh square_mesh(float side, float height, float cx = 0.0f, float cy = 0.0f);

// A UV sphere without the degenerate triangles at its poles.
Mesh uv_sphere_mesh(const glm::vec3& centre, float radius, int segments = 24, int rings = 12);

}  // namespace assm
