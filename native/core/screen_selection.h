#pragma once
// Screen-space multi-resolution (paper section 5.2), CPU reference of
// native/shaders/penumbra_selection.comp and discontinuity.comp: which
// penumbra pixels compute their visibility and which are left to the
// pull-push reconstruction (core/pull_push.h).
#include "shaders/gpu_types.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <functional>
#include <vector>

namespace assm {

// Eq. (4): conservative object-space penumbra width from the smooth
// occluder depth z_occ (light-space depths of the occluder and receiver).
double penumbra_object_size(double light_width, double z_p, double z_occ);

// Eq. (4) with the kernel's z_min (for receivers with no occluder texel
// near p'), from the smaller kernel width of eq. (1) in texels:
// w_l (z_p - z_min) / z_min = kernel_width z_p 2 tan_half / resolution.
double kernel_penumbra_size(double kernel_width, double z_p, double tan_half, int resolution);

// Eq. (5): its screen-space size in pixels, the smallest diameter of the
// projected disk: eta pixels per unit length at unit depth, z_pe the
// camera-space depth (1 for orthographic cameras), n_dot_v = |n . v|.
double penumbra_screen_size(double s_obj, double eta, double z_pe, double n_dot_v);

// Eq. (6), its pattern anchored to the surface rather than to the screen.
// Figure 9's pattern computes a pixel of value v while s_scr < s_min sqrt(v),
// and its values 2^m mark nested lattices of density 2^-m (all, a
// checkerboard, the 2x2 grid, its checkerboard, ...): the computed pixels
// lie on the lattice of spacing about s = s_scr / s_min pixels, at most h.
// A lattice of screen pixels moves over the surface as the camera moves, so
// a receiver is computed in one frame and interpolated by the pull-push in
// the next. Here the same lattice lies on the surface: spacing s pixels at
// the receiver is s_obj |n . v| / s_min in world units (eq. (5) times the
// pixel's size, z_pe / eta), which does not depend on the camera's distance
// or zoom. It is rounded to a power of sqrt(2) (even powers: square cells
// of 2^k; odd: their checkerboard) in the world coordinates across the
// normal's dominant axis, and the pixel computed for a cell is the one
// that the cell's centre, on the receiver's tangent plane, projects into.
// Every pixel is computed where the spacing is a pixel or less, as the
// screen pattern does. x, n: the receiver (world); (i, j): its pixel (GL
// window coordinates, row 0 at the bottom). Float, as the GLSL twin.
bool selected_on_surface(float s_scr, float s_min, int h, const glm::vec3& x, const glm::vec3& n,
                         const gpu::FrameParams& frame, int i, int j);

// Section 5.2: "the discontinuity lines are increased such that their width
// is greater than the maximum allowed pixel spacing", the pattern width h:
// a square of half width h / 2 makes lines 2 (h / 2) + 1 = h + 1 wide.
inline int discontinuity_radius(int pattern_size) { return pattern_size / 2; }

// The discontinuity buffer: a thresholded Sobel filter on the camera depth
// (relative change per pixel > ASSM_SOBEL_DEPTH) and normals (change per
// pixel > ASSM_SOBEL_NORMAL), coverage changes included, widened to a
// square of half width `radius` pixels (discontinuity_radius).
// Arrays are row-major, row 0 at the bottom; depth <= 0 means no surface.
// `rows(n, f)` runs f(begin, end) over [0, n) (the default in one call;
// the CPU backend spreads the bands over its threads).
using RowBands = std::function<void(int n, const std::function<void(int, int)>& f)>;
std::vector<uint8_t> discontinuity_mask(const std::vector<float>& depth, const std::vector<float>& normal,
                                        int width, int height, int radius, const RowBands& rows = {});
// The same into `mask`, with `edge` and `tmp` as scratch: buffers a caller
// keeps from frame to frame allocate nothing.
struct DiscontinuityBuffers {
  std::vector<uint8_t> edge, tmp, mask;
};
void discontinuity_mask(const std::vector<float>& depth, const std::vector<float>& normal, int width, int height,
                        int radius, DiscontinuityBuffers& buffers, const RowBands& rows = {});

}  // namespace assm
