#pragma once
// Screen-space multi-resolution (paper section 5.2), CPU reference of
// native/shaders/penumbra_selection.comp and discontinuity.comp: which
// penumbra pixels compute their visibility and which are left to the
// pull-push reconstruction (core/pull_push.h).
#include "core/surface_lattice.h"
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

// Eq. (6)'s pattern on the surface, and its reconstruction there:
// core/surface_lattice.h.

// The s_scr that eq. (6) reads at each pixel: the smallest of eq. (5)'s
// within the square of half width `radius` around it
// (penumbra_window_radius), +inf where there is none. A rebuilt pixel
// reads samples up to a lattice spacing (at most h) away, so its spacing
// must suit the narrowest penumbra that near. Where z_occ changes within a
// few pixels (one occluder's penumbra ending inside another's), a pixel's
// own s_scr follows the farther occluder while its visibility is as steep
// as the nearer one's: reconstructing it there erred by up to 0.06 and
// moved with the camera. Off an occluder's outline (the outer penumbra) no
// z_occ is known and eq. (4) takes the conservative kernel, which
// overestimates the penumbra where the kernel's z_min is a nearer
// occluder: a window of only h / 2 left the lattice there up to 0.035 off
// at the penumbra's outer edge, where the visibility has a kink.
// `in` and `out` are w x h, row-major (`out` may be `in`); `rows` as
// discontinuity_mask's.
using RowBands = std::function<void(int n, const std::function<void(int, int)>& f)>;
void window_minimum(const std::vector<float>& in, int w, int h, int radius, std::vector<float>& tmp,
                    std::vector<float>& out, const RowBands& rows = {});

// The discontinuity buffer's widening (ASSM_DISCONTINUITY_RADIUS: why
// there), and the window of window_minimum.
inline int discontinuity_radius(int pattern_size) { return ASSM_DISCONTINUITY_RADIUS(pattern_size); }
inline int penumbra_window_radius(int pattern_size) { return ASSM_PENUMBRA_WINDOW_RADIUS(pattern_size); }

// The discontinuity buffer: a thresholded Sobel filter on the camera depth
// (relative change per pixel > ASSM_SOBEL_DEPTH) and normals (change per
// pixel > ASSM_SOBEL_NORMAL), coverage changes included, widened to a
// square of half width `radius` pixels (discontinuity_radius).
// Arrays are row-major, row 0 at the bottom; depth <= 0 means no surface.
// `rows(n, f)` runs f(begin, end) over [0, n) (the default in one call;
// the CPU backend spreads the bands over its threads).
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
