#pragma once
// A shadow map rasterised on the cores: the twin of shadow_map.vert and
// shadow_map.frag with GL_MIN blending (render/shadow_map_pass.h), where GL
// is a software rasteriser whose map neither scales with its threads nor
// comes without a read-back (raster_device, docs/performance.md "Threads").
// Both backends then read this map (the GPU backend uploads it), since its
// coverage differs from GL's at a few texels, each of which moves a
// contour by a texel.
//
// Each casting instance's triangles go to the light's clip space as the
// vertex shader sends them (clip = shadow_view_proj * world, z_s =
// -(shadow_view * world).z, the paper's linear depth of section 3), are
// clipped to GL's depth range -w <= z <= w, and each texel centre a
// triangle covers keeps the smallest z_s, interpolated perspective-
// correctly as GL interpolates v_depth. Texels that no triangle covers are
// +inf, the pass's clear. Both windings are drawn (no culling: open meshes
// cast shadows from both sides).
//
// Coverage and clipping are cpu/raster.h's: centres on a shared edge take
// both triangles and the min keeps the nearer (GL_MIN makes a double hit
// harmless, a gap would let light through). It therefore differs from
// GL's fixed-point rasterisation (llvmpipe snaps vertices to 1/256 of a
// texel, with a top-left rule) at the texel centres within about that of
// an edge, and its depths from GL's in their last bits.
#include "core/frame_control.h"
#include "core/scene.h"
#include "cpu/tiles.h"
#include "shaders/gpu_types.h"

#include <memory>
#include <vector>

namespace assm::cpu {

class ShadowMapRaster {
 public:
  ShadowMapRaster();
  ~ShadowMapRaster();
  // The map of `lp`'s view, resolution^2 texels, rows from the bottom (GL's
  // order, as the pass's read-back) into `depth`.
  void execute(const Scene& scene, const gpu::LightParams& lp, int resolution, std::vector<float>& depth,
               const TileRunner& run, const FrameToken& token);

 private:
  // Kept from map to map: the triangles set up and their tiles (a batch
  // allocated afresh for each map cost its first touch, page faults of
  // some 15 us each on this machine, 2.5 ms of a 2048^2 map of 5k
  // triangles).
  struct Scratch;
  std::unique_ptr<Scratch> scratch_;
};

}  // namespace assm::cpu
