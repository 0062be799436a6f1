#pragma once
// Section 5.2's sparse pixels laid on the surface, and their reconstruction
// there: the CPU reference of native/shaders/surface_lattice.glsl.
//
// Eq. (6) and figure 9 compute a pixel of pattern value v while
// s_scr < s_min sqrt(v); the values 2^m mark nested lattices of density
// 2^-m (all, a checkerboard, the 2x2 grid, its checkerboard, ...), so the
// computed pixels lie on a lattice of spacing about s = s_scr / s_min
// pixels, at most the pattern width h. A lattice of screen pixels moves
// over the surface as the camera moves: a receiver computed in one frame is
// interpolated in the next. Here the lattice lies on the surface instead.
// Its spacing is s pixels across the penumbra's narrowest screen direction,
// where the surface is foreshortened by |n . v| (eq. (5)'s smallest
// diameter): s_obj / s_min in world units, whatever the view. It is at most
// h pixels in the widest direction and rounded up to a power of sqrt(2),
// its code k = ceil(2 log2 spacing): cells of 2^floor(k / 2) in the world
// coordinates across the normal's dominant axis, and for odd k only the
// cells of even parity (their checkerboard). A cell's sample is its centre
// on the receiver's tangent plane, computed by the pixel it projects into;
// the cells grow until they span sqrt(2) pixels across the foreshortening,
// so that each owns that pixel (unless that would pass h).
//
// A sample's visibility is that of the cell's centre, not of its pixel's
// centre, and each pixel of a lattice then takes the bilinear interpolation
// of its four surrounding samples in the lattice's coordinates at its own
// receiver. Both depend on world positions only, so a static receiver keeps
// its value while the camera moves (pans and orbits alike), as long as its
// lattice does; and a linear ramp is rebuilt exactly. Where a surrounding
// sample is missing (the lattice changes, a discontinuity, an oblique
// receiver) a gap is left to the pull-push (core/pull_push.h); receivers
// whose samples would lie beyond the image are computed.
#include "shaders/gpu_types.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <vector>

namespace assm {

// The lattice of code k at a receiver of normal n. Float, as the GLSL twin.
struct SurfaceLattice {
  int k = ASSM_NO_LATTICE;
  float cell = 0.0f;     // the cells' width in world units
  bool checker = false;  // only the cells of even parity hold samples
  int a = 2, u = 0, v = 1;  // the normal's dominant axis and the two across it

  SurfaceLattice() = default;
  SurfaceLattice(int code, const glm::vec3& n);
  bool dense() const { return k == ASSM_NO_LATTICE; }
  glm::vec2 coords(const glm::vec3& x) const { return {x[u], x[v]}; }
  glm::ivec2 cell_of(const glm::vec3& x) const;
  bool holds_sample(glm::ivec2 c) const { return !checker || ((c.x + c.y) & 1) == 0; }
  // Cell c's centre on the tangent plane of the receiver (x, n).
  glm::vec3 centre_on_plane(glm::ivec2 c, const glm::vec3& x, const glm::vec3& n) const;
  // The four samples around x and their bilinear weights in the lattice's
  // coordinates (rotated by 45 degrees on the checkerboard).
  struct Surrounding {
    glm::ivec2 cell[4];
    float weight[4];
  };
  Surrounding surrounding(const glm::vec3& x) const;
};

// Eq. (5)'s camera terms at receiver (x, n): its camera-space depth z_pe
// (1 for orthographic cameras) and |n . v|. The CPU backend's first step
// finds them for eq. (5) and keeps them for the selection, which reads the
// same two.
struct ViewTerms {
  float z_pe = 1.0f, n_dot_v = 0.0f;
};
ViewTerms view_terms(const glm::vec3& x, const glm::vec3& n, const gpu::FrameParams& frame);

// The lattice for eq. (6)'s s_scr at receiver (x, n); dense (every pixel
// computed) where the spacing is a pixel or less, as the screen pattern.
// The first form from the receiver's view_terms.
SurfaceLattice surface_lattice(float s_scr, float s_min, int h, const glm::vec3& n, const gpu::FrameParams& frame,
                               const ViewTerms& view);
inline SurfaceLattice surface_lattice(float s_scr, float s_min, int h, const glm::vec3& x, const glm::vec3& n,
                                      const gpu::FrameParams& frame) {
  return surface_lattice(s_scr, s_min, h, n, frame, view_terms(x, n, frame));
}

// The pixel (GL window coordinates, row 0 at the bottom) that world point
// y projects into; false behind the camera.
bool pixel_of(const glm::vec3& y, const gpu::FrameParams& frame, glm::ivec2& px);
bool in_image(glm::ivec2 px, const gpu::FrameParams& frame);

// Section 5.2's choice for pixel (i, j) with receiver (x, n): whether it
// computes its visibility, and where (`at`: x, or its cell's centre).
struct SurfaceSelection {
  bool computed = true;
  glm::vec3 at{0.0f};
  int k = ASSM_NO_LATTICE;  // the pixel's lattice, to reconstruct it
};
SurfaceSelection select_on_surface(float s_scr, float s_min, int h, const glm::vec3& x, const glm::vec3& n,
                                   const gpu::FrameParams& frame, int i, int j, const ViewTerms& view);
inline SurfaceSelection select_on_surface(float s_scr, float s_min, int h, const glm::vec3& x, const glm::vec3& n,
                                          const gpu::FrameParams& frame, int i, int j) {
  return select_on_surface(s_scr, s_min, h, x, n, frame, i, j, view_terms(x, n, frame));
}
inline bool selected_on_surface(float s_scr, float s_min, int h, const glm::vec3& x, const glm::vec3& n,
                                const gpu::FrameParams& frame, int i, int j) {
  return select_on_surface(s_scr, s_min, h, x, n, frame, i, j).computed;
}

// The reconstruction of pixel (i, j) of lattice `k`, from the known values
// (weight 1) of the image: true with `value` where all four surrounding
// samples are found. `position`, `normal`: the G-buffer (w > 0 covered).
struct LatticeImage {
  const std::vector<glm::vec4>* position = nullptr;
  const std::vector<glm::vec4>* normal = nullptr;
  const std::vector<float>* v = nullptr;
  const std::vector<float>* weight = nullptr;
  const gpu::FrameParams* frame = nullptr;
};
bool lattice_value(const LatticeImage& image, int k, int i, int j, float& value);

// What lattice_value reads for pixel (i, j) of lattice k, found from the
// G-buffer alone: its four surrounding samples' pixels and bilinear
// weights, and whether each lies in the image and shows its cell of the
// same surface. A frame's lights, and a split light's parts, rebuild the
// same lattices over the same G-buffer, so the CPU backend finds a stencil
// once a frame; only the samples' values, and which were computed, change.
struct LatticeStencil {
  std::int16_t k = ASSM_NO_LATTICE;  // as VBuffer::lattice
  bool found = false;  // all four samples lie in the image and show their cells
  std::uint32_t sample[4] = {};  // pixel indices
  float weight[4] = {};
};
LatticeStencil lattice_stencil(const LatticeImage& image, int k, int i, int j);  // reads position and normal
// lattice_value from the stencil: true with `value` where every sample is
// known (weight 1); the same value to the bit.
bool stencil_value(const LatticeStencil& s, const std::vector<float>& v, const std::vector<float>& weight,
                   float& value);

}  // namespace assm
