// One light part's visibility with the CPU backend: GL rasterises each
// shadow map, which is read back once; every per-pixel stage runs on the
// CPU's cores (native/cpu/passes.h).
#include "core/shadow_fit.h"
#include "cpu/passes.h"
#include "render/light_params.h"
#include "render/renderer.h"
#include "render/renderer_frame.h"

namespace assm::render {

gpu::LightParams Renderer::cpu_part(Frame& f, const Light& light, size_t li) {
  const RenderSettings& s = f.s;
  RenderResult& r = f.r;
  const cpu::TileRunner& run = *runner_;
  const size_t n = g_.pixels();
  const PartPlan plan = plan_part(s, f.soft, light);
  const std::vector<ShadowFrustum> views = part_views(f, light, plan.reference);
  gpu::LightParams lp{};
  v_cpu_.clear(n, plan.soft && s.want_debug && r.debug.empty());
  if (views.empty()) return part_params(f, light, ShadowFrustum{});  // unshadowed: visibility 1
  if (plan.reference) return reference_part(f, light, views[0]);
  uint64_t gaps = 0;
  for (size_t vi = 0; vi < views.size(); ++vi) {
    lp = part_params(f, light, views[vi]);
    const int size = plan.soft ? f.map_size : s.shadow_map_size;
    {
      TimedStage t(timers_, "shadow_map");
      shadow_map_.execute(f.scene, gpu_scene_, size);
      ++f.shadow_maps;
    }
    {
      TimedStage t(timers_, "readback_map");
      map_.map.resolution = size;
      map_.map.tan_half = lp.soft.w;
      map_.map.orthographic = lp.shadow.y > 0.0f;
      read_texture(shadow_map_.shadow_map(), GL_RED, 1, map_.map.depth);
      check_gl("the shadow-map read-back");
    }
    f.token.check();
    if (plan.soft) {
      {
        TimedStage t(timers_, "hsm");
        cpu::build_hierarchy(map_, plan.method == Method::Adaptive, run, f.token);
      }
      TimedStage t(timers_, "visibility");
      const cpu::SoftInputs in{int(plan.method), &frame_params_, &lp, &map_,
                               f.discontinuity_cpu};
      const cpu::SoftCounts c = cpu::soft_visibility(g_, in, v_cpu_, run, f.token);
      r.counters["computed_pixels"] += double(c.computed);
      r.counters["skipped_pixels"] += double(c.gaps);
      gaps += c.gaps;
    } else {
      TimedStage t(timers_, "visibility");
      cpu::hard_visibility(g_, lp, &map_.map, v_cpu_.v, run, f.token);
    }
    if (int(li) == s.capture_light && vi == 0 && r.captured.resolution == 0) {
      r.captured.params = lp;
      r.captured.resolution = size;
      r.captured.shadow_map = map_.map.depth;
    }
  }
  if (plan.soft && f.screen_adaptive && gaps > 0) {  // nothing skipped: nothing to fill
    TimedStage t(timers_, "pull_push");
    pull_push_cpu_.execute(v_cpu_, f.w, f.h, run, f.token);
  }
  if (!v_cpu_.debug.empty()) {
    r.debug.resize(4 * n);
    for (size_t i = 0; i < n; ++i)
      for (int c = 0; c < 4; ++c) r.debug[4 * i + size_t(c)] = v_cpu_.debug[i][c];
    flip_rows(r.debug, size_t(f.w), size_t(f.h), 4);
  }
  return lp;
}

}  // namespace assm::render
