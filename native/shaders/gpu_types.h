// Shared by the C++ core and the GLSL passes: constants and the uniform
// blocks that cross the boundary. Layout is std140 on the GLSL side; the
// members come in 16-byte groups (a vec4, uvec4 or mat4, or four floats, or
// two floats and a vec2) so that it matches glm's tight packing (checked by
// the static_asserts below).
#ifdef __cplusplus
#pragma once
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include <cstddef>
namespace assm::gpu {
using vec2 = glm::vec2;
using vec4 = glm::vec4;
using uvec4 = glm::uvec4;
using mat4 = glm::mat4;
#endif

#define ASSM_LIGHT_POINT 0
#define ASSM_LIGHT_SPOT 1
#define ASSM_LIGHT_SUN 2
#define ASSM_LIGHT_AREA 3

#define ASSM_SHAPE_RECTANGLE 0
#define ASSM_SHAPE_ELLIPSE 1

// Disk and ellipse area lights are shaded (unshadowed irradiance) as this
// regular polygon with the same area; their soft shadows are exact ellipses.
#define ASSM_ELLIPSE_VERTICES 16
// Edges of the polygon along which Lambert's formula sums a round light's
// full projected solid angle (its area is exact: pi a b).
#define ASSM_ROUND_SEGMENTS 64
#define ASSM_MAX_LIGHT_VERTICES 16

// The plane that soft shadows back-project onto (section 4.2), per light type.
#define ASSM_PLANE_AREA 0    // the area light's own plane
#define ASSM_PLANE_SPHERE 1  // point and spot lights: the disk through the centre facing the receiver
#define ASSM_PLANE_SUN 2     // sun: its disk of directions, at unit distance from the receiver

// Point lights: six shadow-map faces (a cube map) with this tan of the half
// angle, wider than the cube's 1 so that kernels near a face border still
// lie inside the face that owns the receiver (no seam; see core/light_frustum.h).
#define ASSM_CUBE_FACE_TAN 1.25
// Area and spot lights whose receivers lie beyond one map's widest frustum
// (kMaxShadowTan, core/light_frustum.h) get a rim map of this tan of the
// half angle (86 degrees) beside their centre map; the centre keeps the
// receivers within kMaxShadowTan / ASSM_CUBE_FACE_TAN, the rim the others.
#define ASSM_RIM_SHADOW_TAN 16.0
// An area light whose half-size over its distance to the receiver is below
// this shades as its point limit, radiance x area x cos_l cos_r / d^2 (off
// by about this squared, 1e-5): the polygon formula's float vectors to the
// corners lose every digit to cancellation as the light shrinks.
#define ASSM_SMALL_LIGHT_RATIO 4.0e-3
// LightParams::coverage.y of a map that shades every receiver it holds.
#define ASSM_COVERAGE_ALL 1.0e30

// Point and spot lights with a radius: points of the disk that the
// unshadowed irradiance integrates (lighting.glsl).
#define ASSM_DISK_SAMPLES 32

// Shadow methods (RenderSettings / scene.adaptive_ssm.method).
#define ASSM_METHOD_NONE 0
#define ASSM_METHOD_HARD 1
#define ASSM_METHOD_SSM 2
#define ASSM_METHOD_GBP06 3
#define ASSM_METHOD_PCSS 4
#define ASSM_METHOD_REFERENCE 5
#define ASSM_METHOD_ADAPTIVE 6

// Per-edge integrals of section 4.2.
#define ASSM_INTEGRAL_AREA 0
#define ASSM_INTEGRAL_WEIGHTED 1

// Baseline cost caps, samples per axis (core/soft_visibility.h has the same).
#define ASSM_PCSS_SEARCH_SAMPLES 16
#define ASSM_PCSS_FILTER_SAMPLES 24
#define ASSM_COMPUTE_GROUP 8

// Section 5.2's discontinuity buffer: Sobel thresholds per pixel of the
// camera depth (relative change) and of the normal (change of the unit vector).
#define ASSM_SOBEL_DEPTH 0.02
#define ASSM_SOBEL_NORMAL 0.3
// Section 5.2: "the discontinuity lines are increased such that their width
// is greater than the maximum allowed pixel spacing", the pattern width h:
// a square of half width h / 2 makes lines 2 (h / 2) + 1 = h + 1 wide.
#define ASSM_DISCONTINUITY_RADIUS(pattern_size) ((pattern_size) / 2)
// Section 5.2: the penumbra size eq. (6) reads is the smallest within the
// square of half width h around the pixel. A pixel rebuilt from its lattice
// reads samples up to its spacing away, at most h pixels, so that spacing
// must suit the narrowest penumbra that near (core/screen_selection.h).
#define ASSM_PENUMBRA_WINDOW_RADIUS(pattern_size) (pattern_size)
// Section 5.2's pull-push: the levels whose grid stays on the world as the
// camera pans (core/pull_push.h). The largest pattern (16) leaves gaps of up
// to 15 pixels, which the pull fills by about level log2(16) + 2 = 6.
#define ASSM_PULL_PUSH_ANCHOR_LEVELS 6
// Section 5.2's surface lattice code of a pixel that lies on none (every
// pixel computed there; core/surface_lattice.h).
#define ASSM_NO_LATTICE (-1000)
// Section 6: screen blocks of ASSM_BLOCK^2 pixels (one work group); a block
// with at least this many selected pixels runs whole, the selected pixels of
// the others are packed into a list, and blocks without any are skipped.
#define ASSM_BLOCK 8
// Section 5.1: lambda is at most this many levels finer than eq. (2)'s
// level of the conservative kernel (soft_visibility.glsl continuous_level).
#define ASSM_LEVEL_SLACK 1.0
// Section 5.1: the depth bias at HSM level l > 0 is this times 2^l times
// level 0's (a coarse min-depth texel spans 2^l texels of a sloped surface).
#define ASSM_LEVEL_BIAS 1.5
// Section 3: refinements of eq. (1)'s kernel with the local minimum depth at most.
#define ASSM_KERNEL_REFINEMENTS 16
// Section 4.2, point and spot lights: the back-projection disk leans from
// the map's plane by acos(d.z), so its image grows by 1 / max(d.z, this).
#define ASSM_SPHERE_TILT_MIN_COS 0.2
// Section 4.2: back-projected points are kept within this many light half
// extents of the light centre. A contour edge (or a GBP06 texel) reaching
// beyond, or behind p's plane parallel to the light's, is clipped there in
// homogeneous coordinates (bounded_edge in core/visibility_terms.h and
// receiver.glsl): its parts outside the bound miss the light and add
// nothing, and those behind p's plane can block no ray from p to the light.
#define ASSM_LIFT_BOUND 16.0
// Section 4.2: a visibility further than this outside [0, 1] means the
// centre test and the edges disagree (reconcile_centre).
#define ASSM_CENTRE_SLACK 0.05
#define ASSM_DENSE_BLOCK_PIXELS 52  // 80% of 64, the paper's example ratio
#define ASSM_LIST_GROUP 64          // invocations per group over the packed list

// A facet within this cosine of the shading normal is taken to be the
// shading normal's plane (gbuffer.frag): flat and planar surfaces, whose
// derivatives give their normal only to rounding, clip nothing.
#define ASSM_FACET_SAME_COS 0.99995

// Binding points.
#define ASSM_UBO_FRAME 0
#define ASSM_UBO_LIGHT 1
#define ASSM_SSBO_RECEIVER_WINDOW 8  // receiver_window.comp: 5 ordered float keys
#define ASSM_SSBO_UNFINISHED 5       // soft_visibility.comp: the pixels a budgeted pass left
#define ASSM_SSBO_PENUMBRA_LIST 6    // section 6's packed pixels (penumbra_list.glsl)
#define ASSM_SSBO_PENUMBRA_BLOCKS 7  // its dense blocks
// Texture units: one per input, the same in every pass that reads it.
#define ASSM_TEX_POSITION 0       // G-buffer world position, w coverage
#define ASSM_TEX_NORMAL 1         // G-buffer shading normal
#define ASSM_TEX_SHADOW_MAP 2     // R32F linear depth
#define ASSM_TEX_V_BUFFER 3       // a part's visibility, read by shade.comp
#define ASSM_TEX_HSM 4            // RG32F (min, max) mip chain
#define ASSM_TEX_DISCONTINUITY 5  // section 5.2's marks (R8)
#define ASSM_TEX_ALBEDO 6         // G-buffer albedo
#define ASSM_TEX_WEIGHT 7         // section 5.2's weights, read by surface_reconstruction.comp
#define ASSM_TEX_FACET 8          // G-buffer facet normal (gbuffer.frag)
#define ASSM_TEX_PENUMBRA_SIZE 9  // section 5.2's s_scr per pixel (penumbra_size.comp), read by the selection
#define ASSM_TEX_PENUMBRA_ESTIMATE 10  // ADAPTIVE's class, kernel and lambda per pixel (penumbra_size.comp)
// Image units, bound per pass (GL 4.5 guarantees 8): the roles one pass
// binds together have distinct units.
#define ASSM_IMG_V_BUFFER 0       // visibility out
#define ASSM_IMG_STATE 1          // per-pixel state of the selection and the resumable visibility
#define ASSM_IMG_DEBUG 2          // class, lambda, kernel, computed
#define ASSM_IMG_WEIGHT 3         // 1 computed, 0 a gap for the pull-push
#define ASSM_IMG_FINER 4          // a pyramid's finer level (HSM, pull-push)
#define ASSM_IMG_SAMPLE 4         // xyz where a pixel's visibility is evaluated, w its surface lattice
#define ASSM_IMG_COARSER 5        // its coarser level
#define ASSM_IMG_KERNEL 5         // eq. (1)'s kernel half size where a selected pixel is evaluated
#define ASSM_IMG_RADIANCE 6       // shade.comp's sums
#define ASSM_IMG_SHADE_WEIGHTS 7  // shadowed and unshadowed irradiance
#define ASSM_IMG_MARKS 0          // discontinuity.comp's marks out (its only image)
#define ASSM_IMG_PENUMBRA_SIZE 0  // penumbra_size.comp's s_scr out
#define ASSM_IMG_PENUMBRA_ESTIMATE 1  // and its class, kernel half size and lambda
#define ASSM_IMG_REFERENCE_SUMS 1 // reference.comp's running sums (beside the v-buffer)

struct FrameParams {
  mat4 view;        // world -> camera
  mat4 view_proj;   // world -> camera clip
  vec4 camera_pos;  // xyz world position of the eye, w 1 for perspective, 0 orthographic
  vec4 camera_dir;  // xyz world view direction (orthographic cameras)
  uvec4 size;       // x width, y height
  vec4 screen;      // x eta of eq. (5): pixels per unit length at unit depth
};

struct LightParams {
  vec4 position_type;    // xyz world centre, w ASSM_LIGHT_*
  vec4 axis_u;           // xyz unit X axis of the light, w half size along it (area)
  vec4 axis_v;           // xyz unit Y axis, w half size along it (area)
  vec4 direction_shape;  // xyz unit emission direction (-Z), w ASSM_SHAPE_* (area)
  vec4 emission;         // rgb: radiance (area), intensity (point, spot), irradiance (sun); w radius
  float spot_cos;        // spot: cos(half cone angle)
  float spot_blend;      // spot: blend width in cosine
  float spot_pad0, spot_pad1;
  mat4 shadow_view;      // world -> light space; linear depth is -z (paper section 3)
  mat4 shadow_view_proj; // world -> shadow clip space
  float shadowed;        // 1 if this view has a shadow map
  float orthographic;    // 1 for an orthographic map (the sun's)
  float texel_scale;     // texel size per unit depth (perspective) or texel size (orthographic)
  float slope_bias;      // hard shadows' slope bias scale
  vec4 polygon[ASSM_MAX_LIGHT_VERTICES / 2];  // the light in light space (z = 0), two
                         // vertices per vec4 (xy, zw), counter-clockwise around the centre
  float vertex_count;    // of `polygon`
  float half_x, half_y;  // the light's half extents in the back-projection plane (section 4.2)
  float frustum_tan;     // tan of the shadow frustum's half angle (orthographic: half width)
  float contour_t;       // section 4.1's t
  float integral;        // ASSM_INTEGRAL_*
  float map_resolution;  // shadow-map texels per side
  float bias_scale;      // soft shadows' depth bias, in texels
  float plane_kind;      // ASSM_PLANE_*
  float cube_face;       // 0..5 (+X -X +Y -Y +Z -Z): the face owning the receivers this map
                         // shades; -1 for every receiver
  vec2 round_axes;       // the semi-axes of a round light (disk, ellipse, sphere, sun), 0 for a rectangle
  float kernel_threshold;  // section 5.1: tk of eq. (2) in texels; 0: light-space multi-resolution off
  float blend_width;     // section 5.1's beta
  float s_min;           // section 5.2: s_min of eq. (6); 0: screen-space selection off
  float pattern_size;    // section 5.2: the dithering pattern width h
  float coverage_from, coverage_to;  // this map shades the receivers whose image coordinate
                         // max(|x|, |y|) / d lies in [from, to) (a centre map and its rim;
                         // to = ASSM_COVERAGE_ALL for every receiver)
  vec2 coverage_pad;
};

// The header of section 6's packed list (PenumbraList in
// penumbra_list.glsl): the indirect dispatch arguments of both visibility
// dispatches, then the counts the selection gathered.
struct PenumbraListHeader {
  uvec4 pixel_dispatch;  // xyz: work groups over the packed pixels, w: packed pixel count
  uvec4 block_dispatch;  // xyz: one work group per dense block, w: dense block count
  uvec4 gaps;            // x: penumbra pixels left to the reconstruction
};

#ifdef __cplusplus
static_assert(sizeof(PenumbraListHeader) == 3 * 16);
static_assert(sizeof(FrameParams) == 2 * 64 + 4 * 16);
static_assert(sizeof(LightParams) == 6 * 16 + 2 * 64 + 16 + 8 * 16 + 5 * 16);
static_assert(offsetof(LightParams, shadow_view) == 6 * 16 && offsetof(LightParams, polygon) == 6 * 16 + 2 * 64 + 16);
static_assert(offsetof(LightParams, round_axes) == 6 * 16 + 2 * 64 + 16 + 8 * 16 + 2 * 16 + 8);
}  // namespace assm::gpu
#endif
