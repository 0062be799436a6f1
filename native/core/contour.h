#pragma once
// Contour edges of a 2x2 sample block (paper section 4.1) from the shared
// rule table in shaders/contour_table.h.
#include <glm/vec2.hpp>

#include <array>

namespace assm {

// The block's sides, counter-clockwise from the bottom (y = -1).
enum BlockSide : int { kBottom = 0, kRight = 1, kTop = 2, kLeft = 3 };

struct ContourEdge {
  glm::vec2 a, b;    // block-local end points, occluder on the right of a -> b
  int holder_a = 0;  // sample (0..3) whose depth lifts a to 3D
  int holder_b = 0;
  int side_a = 0;    // the BlockSide each end point lies on (with t = 1 it is
  int side_b = 0;    // also a corner, so the side is not read from a and b)
};

// Local centre of sample k (0 (-1,-1), 1 (1,-1), 2 (1,1), 3 (-1,1)).
glm::vec2 block_sample_centre(int k);

// The edges (0, 1 or 2) of mask m (bit k: sample k occludes) for t in [-1, 1].
int contour_edges(unsigned mask, float t, std::array<ContourEdge, 2>& out);

// contour_edges of all 16 masks for one t, the walk's table: built once per
// thread for each t in use (a light's t at level 0, 1 at coarser levels),
// not once per kernel.
struct ContourRules {
  float t = 0.0f;
  std::array<std::array<ContourEdge, 2>, 16> edges{};
  std::array<int, 16> count{};
};
const ContourRules& contour_rules(float t);

// Figure 5b: whether the block-local point q lies inside the occluder
// contour of mask m (on the right of an edge; mask 0xF: always).
bool inside_contour(unsigned mask, float t, const glm::vec2& q);

}  // namespace assm
