#pragma once
// The CPU backend's frame data: the camera G-buffer and each shadow map
// (rasterised on the cores in place, or by GL and read back once), and the
// per-pixel buffers the CPU passes share. Images keep GL's row order (row 0 at the bottom), as the GPU
// passes see them, so pixel (x, y) means the same on both backends.
#include "core/soft_visibility.h"
#include "core/surface_lattice.h"
#include "shaders/gpu_types.h"

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <vector>

namespace assm::cpu {

struct GBuffer {
  int width = 0, height = 0;
  std::vector<glm::vec4> position;  // world xyz, w coverage
  std::vector<glm::vec4> normal;    // world, facing the eye
  std::vector<glm::vec4> facet;     // world facet normal, on the normal's side; the normal itself where they agree
  std::vector<glm::vec4> albedo;
  size_t pixels() const { return size_t(width) * size_t(height); }
};

// One light view's shadow map with its min/max HSM (section 3) and, for
// section 5.1, every level as a map of its min depths. The map is level 0
// of both, read where it was read back, not copied (a 2048^2 map is 16 MB).
struct ShadowMapHierarchy {
  std::vector<ShadowMapData> levels = std::vector<ShadowMapData>(1);  // levels past 0 built with levels
  Hsm hsm;
  ShadowMapData& map() { return levels[0]; }
  const ShadowMapData& map() const { return levels[0]; }
};

// An ADAPTIVE penumbra pixel between section 5.2's two steps: its kernel
// (section 3), level (5.1) and eq. (5)'s camera terms; its s_scr (eq. 5)
// goes to VBuffer::s_window.
struct PenumbraEstimate {
  glm::dvec2 kernel_half{0.0};
  double lambda = 0.0;
  int level = 0;
  ViewTerms view;  // eq. (5)'s camera terms, which the selection reads too
};

// Per-pixel buffers of one light's visibility (the GPU's VisibilityBuffers).
struct VBuffer {
  std::vector<float> v;       // visibility factor
  std::vector<float> weight;  // 1 known, 0 a gap to reconstruct
  std::vector<int16_t> lattice;  // section 5.2's surface lattice code (core/surface_lattice.h)
  std::vector<glm::vec4> debug;  // class, lambda, kernel width, computed (on request)
  // Section 5.2's scratch, kept from frame to frame: the estimates, and
  // s_scr as the smallest around each pixel (and its row pass).
  std::vector<PenumbraEstimate> estimate;  // where pending
  std::vector<uint8_t> pending;            // 1: the second step remains
  std::vector<float> s_window, s_rows;
  // Before a light's first map: visibility 1, weight 1, no debug values.
  void clear(size_t pixels, bool debug_too);
};

// The frame's accumulated shading (the GPU's ShadePass buffers).
struct ShadeBuffers {
  std::vector<glm::vec4> radiance;  // rgb sum over lights
  std::vector<glm::vec2> weights;   // (visibility x irradiance, irradiance) luminance sums
  void clear(size_t pixels);
};

}  // namespace assm::cpu
