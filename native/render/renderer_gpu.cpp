// One light part's visibility with the GL compute passes.
#include "core/shadow_fit.h"
#include "render/light_params.h"
#include "render/renderer.h"
#include "render/renderer_frame.h"

namespace assm::render {

gpu::LightParams Renderer::gpu_part(Frame& f, const Light& light, size_t li) {
  const RenderSettings& s = f.s;
  RenderResult& r = f.r;
  const PartPlan plan = plan_part(s, f.soft, light);
  const std::vector<ShadowFrustum> views = part_views(f, light, plan.reference);
  gpu::LightParams lp{};
  if (views.empty()) {
    lp = part_params(f, light, ShadowFrustum{});  // unshadowed: the pass writes 1 everywhere
    TimedStage t(timers_, "visibility");
    hard_visibility_.clear(f.w, f.h);
    hard_visibility_.execute(gbuffer_.position(), gbuffer_.normal(), no_shadow_map_);
    v_gl_ = &hard_visibility_.v_buffer();
    return lp;
  }
  if (plan.reference) return reference_part(f, light, views[0]);
  if (plan.soft) soft_buffers_.clear(f.w, f.h);
  else hard_visibility_.clear(f.w, f.h);
  uint32_t gaps = 0;
  // One view per shadow map (six cube faces for a point light), each
  // shading the receivers it owns.
  for (size_t vi = 0; vi < views.size(); ++vi) {
    lp = part_params(f, light, views[vi]);
    {
      TimedStage t(timers_, "shadow_map");
      shadow_map_.execute(f.scene, gpu_scene_, plan.soft ? f.map_size : s.shadow_map_size);
      ++f.shadow_maps;
    }
    const gl::Texture2D& map = shadow_map_.shadow_map();
    if (plan.soft) {
      {
        TimedStage t(timers_, "hsm");
        hsm_.execute(map);
      }
      {
        TimedStage t(timers_, "selection");
        selection_.execute(int(plan.method), gbuffer_.position(), gbuffer_.normal(), map, hsm_.hsm(),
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
        soft_visibility_.execute(int(plan.method), gbuffer_.position(), gbuffer_.normal(), map, hsm_.hsm(),
                                 penumbra_list_, soft_buffers_, f.token);
      }
      r.counters["visibility_dispatches"] += soft_visibility_.passes();
      if (s.want_penumbra_list && r.packed_pixels.empty() && r.dense_blocks.empty()) {
        r.packed_pixels = penumbra_list_.packed_pixels();
        r.dense_blocks = penumbra_list_.dense_blocks();
      }
    } else {
      TimedStage t(timers_, "visibility");
      hard_visibility_.execute(gbuffer_.position(), gbuffer_.normal(), map);
    }
    if (int(li) == s.capture_light && vi == 0 && r.captured.resolution == 0) {
      r.captured.params = lp;
      r.captured.resolution = map.width();
      read_texture(map, GL_RED, 1, r.captured.shadow_map);
    }
    f.token.check();
  }
  if (plan.soft && f.screen_adaptive && gaps > 0) {  // nothing skipped: nothing to fill
    TimedStage t(timers_, "pull_push");
    pull_push_.execute(soft_buffers_.v_buffer, soft_buffers_.weight);
  }
  if (plan.soft && s.want_debug && r.debug.empty()) {
    read_texture(soft_buffers_.debug, GL_RGBA, 4, r.debug);
    flip_rows(r.debug, size_t(f.w), size_t(f.h), 4);
  }
  v_gl_ = plan.soft ? &soft_buffers_.v_buffer : &hard_visibility_.v_buffer();
  return lp;
}

}  // namespace assm::render
