// One light of the frame: its parts (section 8), each part's views and
// visibility technique, the shading of its visibility, and the light's own
// Visibility pass.
#include "core/large_buffer.h"
#include "core/light_frustum.h"
#include "core/light_split.h"
#include "core/shadow_fit.h"
#include "cpu/passes.h"
#include "render/light_params.h"
#include "render/renderer.h"
#include "render/renderer_frame.h"

#include <algorithm>
#include <cmath>

namespace assm::render {

void Renderer::light(Frame& f, size_t li) {
  // The visibility technique of each kind of part (rows, in PartKind's
  // order) on each backend (columns: GPU, CPU).
  static constexpr Technique kTechniques[4][2] = {
      {&Renderer::unshadowed_gpu, &Renderer::unshadowed_cpu},  // PartKind::Unshadowed
      {&Renderer::hard_gpu, &Renderer::hard_cpu},              // PartKind::Hard
      {&Renderer::soft_gpu, &Renderer::soft_cpu},              // PartKind::Soft
      {&Renderer::reference, &Renderer::reference_cpu},        // PartKind::Reference
  };
  const Light& light = f.scene.lights()[li];
  const double lights = double(f.scene.lights().size());
  const std::vector<Light> parts = light_parts(f, light);
  const bool split = parts.size() > 1;
  if (split) begin_split(f, light);
  for (size_t pi = 0; pi < parts.size(); ++pi) {
    f.token.set_step((double(li) + double(pi) / double(parts.size())) / lights,
                     (double(li) + double(pi + 1) / double(parts.size())) / lights);
    const PartPlan plan = plan_part(f.s, f.soft, parts[pi]);
    const Part part{parts[pi], li, plan, part_views(f, parts[pi], plan)};
    f.parts_follow = pi + 1 < parts.size();
    const Technique technique = kTechniques[size_t(part.kind())][f.cpu ? 1 : 0];
    const gpu::LightParams shading = (this->*technique)(f, part);
    f.token.check();
    compose(f, shading, split);
  }
  f.r.counters["light_parts"] += double(parts.size());
  f.r.light_names.push_back(light.name);
  light_visibility(f, split);
  check_gl("the light passes");
}

std::vector<Light> Renderer::light_parts(Frame& f, const Light& light) {
  const RenderSettings& s = f.s;
  f.part_scale = 1.0f;
  // Section 8: the paper's visibility from several smaller parts of a large
  // light, each with its own shadow map, for less of the single light
  // sample approximation (the baselines keep one map per light). The plain
  // area integral measures the light as a whole, so only the
  // irradiance-weighted one (whose parts add up) splits.
  if (s.light_split == 1 || !(s.method == Method::Ssm || s.method == Method::Adaptive) ||
      s.integral != Integral::Weighted || !light.cast_shadow || !can_split(light))
    return {light};
  glm::ivec2 n(s.light_split);
  if (s.light_split == 0) {
    ShadowFrustum fr = fit_shadow_frustum(light, f.bounds, &f.camera);
    if (s.fit_to_view && fr.valid) fr = fit_to_receivers(fr, receiver_window(f, fr), f.scene, occluder_extent(light));
    n = automatic_split(light, fr, f.scene);
  }
  // Section 5.2 samples each part at the whole light's spacing: the parts
  // add up to the light's visibility, whose penumbra is the light's, n
  // times a part's. A part's own s_obj would sample the sum n times more
  // densely than it varies.
  f.part_scale = float(std::max(n.x, n.y));
  return split_area_light(light, n.x, n.y);
}

void Renderer::begin_split(Frame& f, const Light& light) {
  if (!f.cpu) {
    light_shade_.clear(f.w, f.h);
    return;
  }
  // The whole light unshadowed; each part then takes its occlusion away
  // (cpu::shade_occlusion).
  const size_t n = g_.pixels();
  light_shade_cpu_.clear(n);
  TimedStage t(timers_, "shade");
  v_cpu_.clear(n, false);
  cpu::shade(g_, make_light_params(light, ShadowFrustum{}, false, f.map_size, f.s.bias_scale), v_cpu_.v, shade_cpu_,
             &light_shade_cpu_, *runner_, f.token);
}

void Renderer::compose(Frame& f, const gpu::LightParams& shading, bool split) {
  TimedStage t(timers_, "shade");
  if (f.cpu) {
    if (split) cpu::shade_occlusion(g_, shading, v_cpu_.v, shade_cpu_, light_shade_cpu_, *runner_, f.token);
    else cpu::shade(g_, shading, v_cpu_.v, shade_cpu_, nullptr, *runner_, f.token);
    return;
  }
  shade_.accumulate(gbuffer_.position(), gbuffer_.normal(), gbuffer_.albedo(), *v_gl_);
  if (split) light_shade_.accumulate(gbuffer_.position(), gbuffer_.normal(), gbuffer_.albedo(), *v_gl_);
}

void Renderer::light_visibility(Frame& f, bool split) {
  std::vector<float>& v = f.r.light_visibility.emplace_back();
  if (split) {
    // The parts' shadowed over unshadowed irradiance.
    std::vector<glm::vec2> gpu_weights;
    if (!f.cpu) read_texture(light_shade_.weights(), GL_RG, 2, gpu_weights);
    const std::vector<glm::vec2>& weights = f.cpu ? light_shade_cpu_.weights : gpu_weights;
    reserve_large(v, weights.size());
    v.resize(weights.size());
    for (size_t i = 0; i < v.size(); ++i)
      v[i] = weights[i].y > 0.0f ? std::min(weights[i].x / weights[i].y, 1.0f) : 1.0f;
  } else if (f.cpu) {
    reserve_large(v, v_cpu_.v.size());
    v = v_cpu_.v;
  } else {
    read_texture(*v_gl_, GL_RED, 1, v);
  }
  result_rows(f.s, v, f.w, f.h, 1);
}

std::vector<ShadowFrustum> Renderer::part_views(Frame& f, const Light& light, const PartPlan& p) {
  std::vector<ShadowFrustum> views = p.shadowed ? shadow_views(light, f.bounds, &f.camera) : std::vector<ShadowFrustum>{};
  if (f.s.method == Method::Reference && has_soft_shadows(light) && !p.reference)
    f.r.warnings.push_back("light '" + light.name + "': REFERENCE renders area lights only; ADAPTIVE used");
  if (p.shadowed && light.type == LightType::Sun && light.angle > kMaxSunAngle)
    f.r.warnings.push_back("sun '" + light.name + "': its angle of " +
                           std::to_string(int(std::lround(light.angle * 180.0 / M_PI))) +
                           " degrees is wider than a shadow map can represent; its shadows are those of a " +
                           std::to_string(int(std::lround(kMaxSunAngle * 180.0 / M_PI))) + " degree sun");
  if (p.reference || views.size() != 1 || views[0].cube_face >= 0) return views;  // REFERENCE: per sample
  const ShadowFrustum scene_fit = views[0];
  float receivers_tan = views[0].orthographic ? 0.0f : bounds_tan(views[0], f.bounds);
  if (f.s.fit_to_view) {
    TimedStage t(timers_, "fit");
    const ReceiverWindow window = receiver_window(f, views[0]);
    receivers_tan = window.widest();
    const float before = views[0].half_extent;
    views[0] = fit_to_receivers(views[0], window, f.scene, p.soft ? occluder_extent(light) : glm::vec2(0.0f));
    f.fit_ratio_sum += double(views[0].half_extent / before);
    ++f.fitted_maps;
  }
  // Maps that follow the camera (fitted ones, the sun's) snapped to a
  // ladder and to whole texels, so they hold still as it moves.
  views[0] = stabilise(views[0], fit_shadow_frustum(light, f.bounds), p.soft ? f.map_size : f.s.shadow_map_size);
  add_rim_view(views, scene_fit, light, receivers_tan);
  const bool reaches_beyond = light.type == LightType::Area ||
                              (light.type == LightType::Spot && std::tan(0.5f * light.spot_size) > ASSM_RIM_SHADOW_TAN);
  if (reaches_beyond && receivers_tan > float(ASSM_RIM_SHADOW_TAN)) {
    const std::string note = "light '" + light.name + "': receivers more than 86 degrees off its axis (or off a " +
                             "part's) are beyond its shadow maps and left unlit; a smaller light or more parts " +
                             "(light_split) reach them";
    if (std::find(f.r.warnings.begin(), f.r.warnings.end(), note) == f.r.warnings.end()) f.r.warnings.push_back(note);
  }
  return views;
}

gpu::LightParams Renderer::part_params(const Frame& f, const Part& part, const ShadowFrustum& view) {
  const RenderSettings& s = f.s;
  const PartPlan& plan = part.plan;
  gpu::LightParams lp = make_light_params(part.light, view, plan.shadowed, plan.soft ? f.map_size : s.shadow_map_size,
                                          s.bias_scale, s.contour_t, int(s.integral));
  lp.kernel_threshold = s.light_adaptive ? s.kernel_threshold : 0.0f;
  lp.blend_width = s.blend_width;
  lp.s_min = f.screen_adaptive ? s.s_min / f.part_scale : 0.0f;
  lp.pattern_size = float(s.pattern_size);
  glNamedBufferSubData(light_ubo_.id(), 0, sizeof(lp), &lp);
  return lp;
}

}  // namespace assm::render
