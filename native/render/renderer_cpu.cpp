// The visibility techniques of the CPU backend: each shadow map rasterised
// by GL and read back once, or on the cores (raster_device, for either
// backend: Renderer::shadow_map); every per-pixel stage runs on the CPU's
// cores (native/cpu/passes.h).
#include "core/large_buffer.h"
#include "cpu/map_raster.h"
#include "cpu/passes.h"
#include "render/light_params.h"
#include "render/renderer.h"
#include "render/renderer_frame.h"

#include <algorithm>

namespace assm::render {

void Renderer::shadow_map(Frame& f, const gpu::LightParams& lp, int map_size) {
  TimedStage t(timers_, "shadow_map");
  if (f.raster_on_cores) {
    map_raster_.execute(f.scene, lp, map_size, map_.map().depth, *runner_, f.token);
    if (!f.cpu) shadow_map_.upload(map_.map().depth, map_size);  // the GPU backend's passes sample it
  } else {
    shadow_map_.execute(f.scene, gpu_scene_, map_size);
  }
}

void Renderer::read_map(Frame& f, const gpu::LightParams& lp, int map_size) {
  set_map_view(lp, map_size);
  if (f.raster_on_cores) return;  // rasterised into it
  TimedStage t(timers_, "readback_map");
  read_texture(shadow_map_.shadow_map(), GL_RED, 1, map_.map().depth);
  check_gl("the shadow-map read-back");
  f.token.check();
}

void Renderer::set_map_view(const gpu::LightParams& lp, int map_size) {
  ShadowMapData& map = map_.map();
  map.resolution = map_size;
  map.tan_half = lp.frustum_tan;
  map.orthographic = lp.orthographic > 0.0f;
}

gpu::LightParams Renderer::unshadowed_cpu(Frame& f, const Part& part) {
  v_cpu_.clear(g_.pixels(), false);  // visibility 1
  return part_params(f, part, ShadowFrustum{});
}

// Hard shadows: one depth test per pixel.
gpu::LightParams Renderer::hard_cpu(Frame& f, const Part& part) {
  v_cpu_.clear(g_.pixels(), false);
  const int size = f.s.shadow_map_size;
  return for_each_map(f, part, size, [&](const gpu::LightParams& lp, const gl::Texture2D&, size_t) {
    read_map(f, lp, size);
    TimedStage t(timers_, "visibility");
    cpu::hard_visibility(g_, lp, &map_.map(), v_cpu_.v, *runner_, f.token);
  });
}

// The soft methods: the HSM (section 3), then per pixel classification,
// section 5.2's selection and the visibility (sections 4 and 5.1) in one
// pass over work-stealing tiles, and the pull-push of the gaps.
gpu::LightParams Renderer::soft_cpu(Frame& f, const Part& part) {
  RenderResult& r = f.r;
  const size_t n = g_.pixels();
  v_cpu_.clear(n, f.s.want_debug && r.debug.empty());
  uint64_t gaps = 0;
  const gpu::LightParams lp = for_each_map(f, part, f.map_size, [&](const gpu::LightParams& view_lp,
                                                                    const gl::Texture2D&, size_t) {
    read_map(f, view_lp, f.map_size);
    {
      TimedStage t(timers_, "hsm");
      cpu::build_hierarchy(map_, part.plan.method == Method::Adaptive, *runner_, f.token);
    }
    TimedStage t(timers_, "visibility");
    const cpu::SoftInputs in{int(part.plan.method), &frame_params_, &view_lp, &map_, f.discontinuity_cpu};
    const cpu::SoftCounts c = cpu::soft_visibility(g_, in, v_cpu_, *runner_, f.token);
    r.counters["computed_pixels"] += double(c.computed);
    r.counters["skipped_pixels"] += double(c.gaps);
    gaps += c.gaps;
  });
  if (f.screen_adaptive && gaps > 0) {
    TimedStage t(timers_, "surface_reconstruction");
    gaps = surface_reconstruction_cpu_.execute(g_, frame_params_, v_cpu_, f.parts_follow, *runner_, f.token);
    r.counters["pull_push_pixels"] += double(gaps);
  }
  if (f.screen_adaptive && gaps > 0) {  // nothing skipped: nothing to fill
    TimedStage t(timers_, "pull_push");
    pull_push_cpu_.execute(v_cpu_, f.w, f.h, pull_push_origin(frame_params_.view_proj, f.w, f.h), *runner_,
                           f.token);
  }
  if (!v_cpu_.debug.empty()) {
    r.debug.resize(4 * n);
    for (size_t i = 0; i < n; ++i)
      for (int c = 0; c < 4; ++c) r.debug[4 * i + size_t(c)] = v_cpu_.debug[i][c];
    result_rows(f.s, r.debug, f.w, f.h, 4);
  }
  return lp;
}

// REFERENCE: each light sample's hard maps rasterised where the frame
// rasterises (raster_device: on the cores, or by GL and read back), and
// depth-tested per pixel on the cores (cpu::reference_sums). Testing a map
// while GL rasterised the next saved nothing measurable: a software GL's
// threads already take every core.
gpu::LightParams Renderer::reference_cpu(Frame& f, const Part& part) {
  const RenderSettings& s = f.s;
  const ShadowFrustum& centre = part.views[0];
  const size_t n = g_.pixels();
  reserve_large(reference_sums_, n);
  reference_sums_.assign(n, glm::vec2(0.0f));
  const std::vector<glm::vec2> points = light_sample_points(part.light, s.light_samples);
  for (size_t k = 0; k < points.size(); ++k) {
    f.token.check();
    f.token.report(double(k) / double(points.size()));
    const ReferenceSample sample = [&] {
      TimedStage t(timers_, "fit");
      return reference_sample(part.light, points[k], f.bounds, f.scene, s.fit_to_view,
                              [&](const ShadowFrustum& v) { return cpu::receiver_window(g_, v, *runner_, f.token); });
    }();
    for (const ShadowFrustum& view : sample.views) {
      const gpu::LightParams lp =
          make_light_params(sample.light, view, true, s.shadow_map_size, s.bias_scale, 0.0f, int(s.integral));
      glNamedBufferSubData(light_ubo_.id(), 0, sizeof(lp), &lp);  // GL's map pass reads it there
      shadow_map(f, lp, s.shadow_map_size);
      read_map(f, lp, s.shadow_map_size);
      TimedStage t(timers_, "visibility");
      cpu::reference_sums(g_, lp, map_.map(), reference_sums_, *runner_, f.token);
    }
  }
  check_gl("the REFERENCE maps");
  // reference.comp's resolve: the weighted share of samples that see the
  // light (1 where no sample has a weight).
  TimedStage t(timers_, "visibility");
  v_cpu_.clear(n, false);
  for (size_t i = 0; i < n; ++i) {
    const glm::vec2 a = reference_sums_[i];
    if (a.y > 0.0f) v_cpu_.v[i] = std::clamp(a.x / a.y, 0.0f, 1.0f);
  }
  f.shadow_maps += uint32_t(s.light_samples);
  return part_params(f, part, centre);  // the centre's, for shading
}

}  // namespace assm::render
