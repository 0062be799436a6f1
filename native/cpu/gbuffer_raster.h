#pragma once
// The camera's G-buffer rasterised on the cores: the twin of gbuffer.vert
// and gbuffer.frag with GL_LESS depth testing (render/gbuffer_pass.h), where
// GL is a software rasteriser whose G-buffer neither scales with its
// threads nor comes without a read-back (raster_device, docs/performance.md
// "Threads"). Both backends then read this G-buffer (the GPU backend
// uploads it), as they read the cores' shadow maps (cpu/map_raster.h).
//
// Each camera-visible instance's triangles, in GL's draw order (by
// material, then in the mesh's order, degenerate ones skipped as
// render/gpu_scene.cpp skips them), go to clip space as the vertex shader
// sends them, are clipped as cpu/raster.h clips, and each pixel centre
// keeps the triangle of the smallest window depth z / w (the first drawn
// where two tie: GL_LESS). That triangle's attributes are then read once
// per pixel, perspective-correctly as GL interpolates them: the world
// position, the shading normal normalised and turned to the eye where the
// triangle is a back face (or a front face of a mirrored instance), the
// world normal of the triangle's plane on the eye's side (the shader's
// cross of dFdx and dFdy, here exact), and the material's albedo. Pixels
// no triangle covers are all zero, the pass's clear (coverage 0).
//
// The targets are kept as floats: GL's 16-bit targets would round the
// normals to about 1e-3, which the GPU backend's uploaded targets then
// keep as the cores' (32-bit formats, render/gbuffer_pass.h).
#include "core/frame_control.h"
#include "core/scene.h"
#include "cpu/frame.h"
#include "cpu/tiles.h"
#include "shaders/gpu_types.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace assm::cpu {

class GBufferRaster {
 public:
  GBufferRaster();
  ~GBufferRaster();
  // The G-buffer of camera `frame` (FrameParams' view_proj, camera_pos,
  // camera_dir), width x height pixels, rows from the bottom (GL's order,
  // as the pass's read-back) into `g`.
  void execute(const Scene& scene, const gpu::FrameParams& frame, int width, int height, GBuffer& g,
               const TileRunner& run, const FrameToken& token);

 private:
  struct Scratch;
  std::unique_ptr<Scratch> scratch_;  // kept from frame to frame: the depth and triangle of each pixel
};

}  // namespace assm::cpu
