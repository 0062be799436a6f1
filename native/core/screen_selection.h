#pragma once
// Screen-space multi-resolution (paper section 5.2), CPU reference of
// native/shaders/penumbra_selection.comp and discontinuity.comp: which
// penumbra pixels compute their visibility and which are left to the
// pull-push reconstruction (core/pull_push.h).
#include <cstdint>
#include <functional>
#include <vector>

namespace assm {

// The dithering pattern of figure 9 generalised to h = 2, 4, 8, 16: a pixel
// of value v is computed while s_scr < s_min sqrt(v). Values 2^m mark nested
// lattices of density 2^-m (1 everywhere, 2 a checkerboard, 4 the 2x2 grid,
// 8 its checkerboard, ...), so the density falls as (s_min / s_scr)^2; the
// origin of each h x h tile is +inf (always computed), which bounds the
// spacing of computed pixels by h.
double dither_pattern(int i, int j, int h);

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

// Eq. (6) for pixel (i, j) (GL window coordinates, row 0 at the bottom).
bool selected_by_pattern(double s_scr, double s_min, int i, int j, int h);

// The discontinuity buffer: a thresholded Sobel filter on the camera depth
// (relative change per pixel > ASSM_SOBEL_DEPTH) and normals (change per
// pixel > ASSM_SOBEL_NORMAL), coverage changes included, widened to a
// square of `radius` pixels (the pattern width, the largest spacing).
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
