// The visibility techniques of the GPU backend: a light part's visibility
// with the GL compute passes (native/render/*_pass.cpp).
#include "core/pull_push.h"
#include "render/light_params.h"
#include "render/renderer.h"
#include "render/renderer_frame.h"

namespace assm::render {

gpu::LightParams Renderer::unshadowed_gpu(Frame& f, const Part& part) {
  const gpu::LightParams lp = part_params(f, part, ShadowFrustum{});
  TimedStage t(timers_, "visibility");
  hard_visibility_.clear(f.w, f.h);
  // No map: 1 everywhere.
  hard_visibility_.execute(gbuffer_.position(), gbuffer_.normal(), gbuffer_.facet(), no_shadow_map_);
  v_gl_ = &hard_visibility_.v_buffer();
  return lp;
}

// Hard shadows: one depth test per pixel (hard_visibility.comp).
gpu::LightParams Renderer::hard_gpu(Frame& f, const Part& part) {
  hard_visibility_.clear(f.w, f.h);
  const gpu::LightParams lp =
      for_each_map(f, part, f.s.shadow_map_size, [&](const gpu::LightParams&, const gl::Texture2D& map, size_t) {
        TimedStage t(timers_, "visibility");
        hard_visibility_.execute(gbuffer_.position(), gbuffer_.normal(), gbuffer_.facet(), map);
      });
  v_gl_ = &hard_visibility_.v_buffer();
  return lp;
}

// The soft methods: the HSM (section 3), then classification and section
// 5.2's selection into the penumbra list (section 6), the visibility of the
// listed pixels (sections 4 and 5.1), and the pull-push of the gaps.
gpu::LightParams Renderer::soft_gpu(Frame& f, const Part& part) {
  RenderResult& r = f.r;
  soft_buffers_.clear(f.w, f.h);
  uint32_t gaps = 0;
  const int method = int(part.plan.method);
  const gpu::LightParams lp = for_each_map(f, part, f.map_size, [&](const gpu::LightParams&, const gl::Texture2D& map,
                                                                    size_t) {
    {
      TimedStage t(timers_, "hsm");
      hsm_.execute(map);
    }
    {
      TimedStage t(timers_, "selection");
      selection_.execute(method, gbuffer_.position(), gbuffer_.normal(), gbuffer_.facet(), map, hsm_.hsm(),
                         *f.discontinuity, soft_buffers_, penumbra_list_);
    }
    const PenumbraCounts counts = penumbra_list_.counts();
    r.counters["packed_pixels"] += counts.packed_pixels;
    r.counters["dense_blocks"] += counts.dense_blocks;
    r.counters["skipped_pixels"] += counts.gaps;
    gaps += counts.gaps;
    f.token.check();
    {
      TimedStage t(timers_, "visibility");
      soft_visibility_.execute(method, gbuffer_.position(), gbuffer_.normal(), gbuffer_.facet(), map, hsm_.hsm(),
                               penumbra_list_, soft_buffers_, f.token);
    }
    r.counters["visibility_dispatches"] += soft_visibility_.passes();
    if (f.s.want_penumbra_list && r.packed_pixels.empty() && r.dense_blocks.empty()) {
      r.packed_pixels = penumbra_list_.packed_pixels();
      r.dense_blocks = penumbra_list_.dense_blocks();
    }
  });
  if (f.screen_adaptive && gaps > 0) {
    TimedStage t(timers_, "surface_reconstruction");
    surface_reconstruction_.execute(gbuffer_.position(), gbuffer_.normal(), soft_buffers_);
  }
  if (f.screen_adaptive && gaps > 0) {  // nothing skipped: nothing to fill
    TimedStage t(timers_, "pull_push");
    pull_push_.execute(soft_buffers_.v_buffer, soft_buffers_.weight,
                       pull_push_origin(frame_params_.view_proj, f.w, f.h));
  }
  if (f.s.want_debug && r.debug.empty()) {
    read_texture(soft_buffers_.debug, GL_RGBA, 4, r.debug);
    result_rows(f.s, r.debug, f.w, f.h, 4);
  }
  v_gl_ = &soft_buffers_.v_buffer;
  return lp;
}

// REFERENCE: per light sample one rasterised map and one depth test per
// pixel (reference.comp).
gpu::LightParams Renderer::reference(Frame& f, const Part& part) {
  const RenderSettings& s = f.s;
  const ShadowFrustum& centre = part.views[0];
  part_params(f, part, centre);
  if (!reference_) reference_ = std::make_unique<ReferencePass>();
  {
    TimedStage t(timers_, "visibility");
    // Each sample's map where the frame rasterises (raster_device): the
    // cores' uploaded, as the CPU backend's REFERENCE reads it.
    const ReferenceMapSource cores = [&](const gpu::LightParams& lp, int size) -> const gl::Texture2D& {
      shadow_map(f, lp, size);  // rasterised on the cores, uploaded
      return shadow_map_.shadow_map();
    };
    reference_->execute(f.scene, gpu_scene_, part.light, f.bounds, gbuffer_.position(), gbuffer_.normal(),
                        gbuffer_.facet(), light_ubo_.id(),
                        {s.light_samples, s.shadow_map_size, s.bias_scale, int(s.integral), s.fit_to_view}, f.token,
                        f.raster_on_cores ? cores : ReferenceMapSource{});
  }
  v_gl_ = &reference_->v_buffer();
  f.shadow_maps += uint32_t(s.light_samples);
  return part_params(f, part, centre);  // the centre's again, for shading
}

}  // namespace assm::render
