#pragma once
// The CPU backend's passes: every per-pixel stage of the frame after GL has
// rasterised the G-buffer and a shadow map, on the TileRunner's threads.
// Each is the CPU twin of a compute shader and runs the core's algorithm
// (core/soft_visibility.h, core/screen_selection.h, core/pull_push.h,
// core/lighting.h); the GPU passes are in native/render/.
#include "core/frame_control.h"
#include "core/pull_push.h"
#include "core/screen_selection.h"
#include "core/surface_lattice.h"
#include "core/shadow_fit.h"
#include "cpu/frame.h"
#include "cpu/tiles.h"

namespace assm::cpu {

// Section 3's min/max HSM of `h.map()` (hsm.comp), and with `levels` every
// level as a map of its min depths (section 5.1).
void build_hierarchy(ShadowMapHierarchy& h, bool levels, const TileRunner& run, const FrameToken& token);

// The receivers' window in a light view (receiver_window.comp).
ReceiverWindow receiver_window(const GBuffer& g, const ShadowFrustum& view, const TileRunner& run,
                               const FrameToken& token);

// Section 5.2's discontinuity buffer (discontinuity.comp) for the camera
// `view`, widened by `radius` pixels, in buffers kept from frame to frame.
class DiscontinuityPass {
 public:
  const std::vector<uint8_t>& execute(const GBuffer& g, const glm::mat4& view, int radius, const TileRunner& run,
                                      const FrameToken& token);

 private:
  std::vector<float> depth_, normal_;
  DiscontinuityBuffers buffers_;
};

// Section 5.2's reconstruction on the surface (surface_lattice.comp): each
// pixel of a lattice takes the interpolation of its cell's samples where
// they are all found (core/surface_lattice.h); returns the gaps left. A
// pixel's stencil (which samples, their weights) depends on the G-buffer
// and its lattice alone: with `keep` (more parts of a split light follow,
// section 8, whose pixels mostly keep their lattice) the stencils are kept
// for the rest of the frame, and any kept one that fits is used.
class SurfaceReconstructionPass {
 public:
  void begin_frame();  // after each G-buffer read-back: the kept stencils no longer hold
  uint64_t execute(const GBuffer& g, const gpu::FrameParams& frame, VBuffer& v, bool keep, const TileRunner& run,
                   const FrameToken& token);

 private:
  std::vector<float> v_, weight_;
  std::vector<LatticeStencil> stencils_;  // by pixel, kept where stamp_ is frame_
  std::vector<std::uint32_t> stamp_;
  std::uint32_t frame_ = 1;
};

// Section 5.2's pull-push (pull_push.comp) of `v`'s gaps (weight 0), each
// level's rows in parallel, in a pyramid kept from part to part.
class PullPushPass {
 public:
  void execute(VBuffer& v, int width, int height, glm::ivec2 origin, const TileRunner& run,
               const FrameToken& token);

 private:
  PullPush pyramid_;
};

struct SoftInputs {
  int method = ASSM_METHOD_SSM;  // ASSM_METHOD_SSM, _GBP06, _PCSS or _ADAPTIVE
  const gpu::FrameParams* frame = nullptr;
  const gpu::LightParams* light = nullptr;
  const ShadowMapHierarchy* map = nullptr;
  const std::vector<uint8_t>* discontinuity = nullptr;  // null: section 5.2 off
};

struct SoftCounts {
  uint64_t computed = 0;  // pixels whose visibility ran (section 3's penumbra, selected by 5.2)
  uint64_t gaps = 0;      // penumbra pixels left to the reconstruction
};

// Classification, selection and visibility of one shadow map's receivers
// (penumbra_selection.comp and soft_visibility.comp): exact lit and umbra
// values, the selected penumbra pixels computed, the others marked as gaps.
// Pixels that another cube face owns are left as they are.
SoftCounts soft_visibility(const GBuffer& g, const SoftInputs& in, VBuffer& out, const TileRunner& run,
                           const FrameToken& token);

// Hard shadows from the light centre (hard_visibility.comp); `map` null for
// an unshadowed light (visibility 1).
void hard_visibility(const GBuffer& g, const gpu::LightParams& light, const ShadowMapData* map,
                     std::vector<float>& v, const TileRunner& run, const FrameToken& token);

// REFERENCE's sums for one light sample's hard map (reference.comp): per
// pixel that the map owns, (w x visible, w) added to `sums`, w the sample's
// irradiance term cos_r cos_l / d^2 for the weighted integral and 1 for the
// plain one, visible the depth test of the receiver's own texel. `light`:
// the light moved to the sample.
void reference_sums(const GBuffer& g, const gpu::LightParams& light, const ShadowMapData& map,
                    std::vector<glm::vec2>& sums, const TileRunner& run, const FrameToken& token);

// Adds one light's Lambert shading with visibility `v` (shade.comp) to
// `out`, and to `also` when given (a split light's own Visibility pass).
void shade(const GBuffer& g, const gpu::LightParams& light, const std::vector<float>& v, ShadeBuffers& out,
           ShadeBuffers* also, const TileRunner& run, const FrameToken& token);

// A split light (section 8) on the CPU: its whole unshadowed shading is
// added once (shade with visibility 1), then each part takes away what its
// occluders hide, E_k (1 - V_k), from `out` and from the light's own
// `light_out`. The parts' irradiances E_k add up to the light's (the Lambert
// integral of section 4.2 is additive over a partition of the light), so
// this is the sum of the parts' E_k V_k, but lit pixels (V_k = 1, most of a
// frame) cost nothing per part.
void shade_occlusion(const GBuffer& g, const gpu::LightParams& part, const std::vector<float>& v,
                     ShadeBuffers& out, ShadeBuffers& light_out, const TileRunner& run, const FrameToken& token);

}  // namespace assm::cpu
