#include "render/renderer.h"

#include "core/light_frustum.h"
#include "core/light_split.h"
#include "core/shadow_fit.h"
#include "render/light_params.h"

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <bit>
#include <chrono>
#include <cstring>
#include <stdexcept>

namespace assm::render {
namespace {

// Frame memory the renderer allocates per camera pixel (G-buffer, v-buffer,
// accumulators), used to refuse absurd sizes before the driver does.
constexpr double kBytesPerPixel = 16 + 8 + 8 + 4 + 4 + 16 + 8;
constexpr double kMaxFrameBytes = 6.0 * (1ull << 30);

template <class T>
void read_texture(const gl::Texture2D& t, GLenum format, int channels, std::vector<T>& out) {
  out.resize(size_t(t.width()) * size_t(t.height()) * size_t(channels));
  glGetTextureImage(t.id(), 0, format, GL_FLOAT, GLsizei(out.size() * sizeof(T)), out.data());
}

// GL images start at the bottom row; results start at the top.
void flip_rows(std::vector<float>& data, size_t width, size_t height, size_t channels) {
  const size_t row = width * channels;
  for (size_t y = 0; y < height / 2; ++y)
    std::swap_ranges(data.begin() + long(y * row), data.begin() + long((y + 1) * row),
                     data.begin() + long((height - 1 - y) * row));
}

void check_gl(const char* stage) {
  const GLenum e = glGetError();
  if (e == GL_OUT_OF_MEMORY)
    throw std::runtime_error(std::string("the GPU ran out of memory during ") + stage);
  if (e != GL_NO_ERROR)
    throw std::runtime_error(std::string("GL error 0x") + std::to_string(e) + " during " + stage);
}

}  // namespace

namespace {
const std::pair<const char*, Method> kMethods[] = {
    {"NONE", Method::None}, {"HARD", Method::Hard},   {"SSM", Method::Ssm},
    {"GBP06", Method::Gbp06}, {"PCSS", Method::Pcss}, {"REFERENCE", Method::Reference},
    {"ADAPTIVE", Method::Adaptive}};
}

Method method_from_string(const std::string& s) {
  for (const auto& [name, m] : kMethods)
    if (s == name) return m;
  throw std::invalid_argument("unknown shadow method '" + s +
                              "' (NONE, HARD, SSM, GBP06, PCSS, REFERENCE or ADAPTIVE)");
}

std::string to_string(Method m) {
  for (const auto& [name, v] : kMethods)
    if (v == m) return name;
  return "?";
}

Integral integral_from_string(const std::string& s) {
  if (s == "AREA") return Integral::Area;
  if (s == "WEIGHTED") return Integral::Weighted;
  throw std::invalid_argument("unknown integral '" + s + "' (AREA or WEIGHTED)");
}

ShadowMapData CapturedLight::shadow_map_data() const {
  ShadowMapData sm;
  sm.resolution = resolution;
  sm.tan_half = params.soft.w;
  sm.orthographic = params.shadow.y > 0.0f;
  sm.depth = shadow_map;
  return sm;
}

Receiver CapturedLight::receiver(const glm::vec3& p, const glm::vec3& n) const {
  Receiver r;
  r.p = glm::dvec3(params.shadow_view * glm::vec4(p, 1.0f));
  r.n = glm::normalize(glm::dvec3(glm::mat3(params.shadow_view) * n));
  const bool ortho = params.shadow.y > 0.0f;
  r.bias = soft_shadow_bias(params.soft_params.w, params.soft.w, resolution, ortho ? 1.0 : std::max(-r.p.z, 0.0));
  r.set_light_plane(int(params.plane.x));
  return r;
}

Renderer::Renderer() {
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_texture_size_);
  glGetIntegerv(GL_MAX_FRAMEBUFFER_WIDTH, &max_fb_width_);
  glGetIntegerv(GL_MAX_FRAMEBUFFER_HEIGHT, &max_fb_height_);
  frame_ubo_ = gl::Buffer::create();
  glNamedBufferStorage(frame_ubo_.id(), sizeof(gpu::FrameParams), nullptr, GL_DYNAMIC_STORAGE_BIT);
  light_ubo_ = gl::Buffer::create();
  glNamedBufferStorage(light_ubo_.id(), sizeof(gpu::LightParams), nullptr, GL_DYNAMIC_STORAGE_BIT);
  no_shadow_map_ = gl::Texture2D(GL_R32F, 1, 1);
  const float far = 1e30f;
  glClearTexImage(no_shadow_map_.id(), 0, GL_RED, GL_FLOAT, &far);
  no_discontinuity_ = gl::Texture2D(GL_R8, 1, 1);
  const float zero = 0.0f;
  glClearTexImage(no_discontinuity_.id(), 0, GL_RED, GL_FLOAT, &zero);
  check_gl("renderer set-up");
}

void Renderer::check_limits(const Camera& camera, const RenderSettings& s) const {
  const auto limit = std::min({max_texture_size_, max_fb_width_, max_fb_height_});
  if (camera.width > uint32_t(limit) || camera.height > uint32_t(limit))
    throw std::invalid_argument("resolution " + std::to_string(camera.width) + "x" +
                                std::to_string(camera.height) + " exceeds this GL's limit of " +
                                std::to_string(limit) + " pixels per side");
  if (double(camera.width) * double(camera.height) * kBytesPerPixel > kMaxFrameBytes)
    throw std::invalid_argument("resolution " + std::to_string(camera.width) + "x" +
                                std::to_string(camera.height) + " needs more than " +
                                std::to_string(int(kMaxFrameBytes / (1 << 30))) +
                                " GiB of frame buffers");
  if (s.shadow_map_size < 16 || s.shadow_map_size > max_texture_size_)
    throw std::invalid_argument("shadow_map_size must be in [16, " +
                                std::to_string(max_texture_size_) + "], got " +
                                std::to_string(s.shadow_map_size));
  if (!(s.bias_scale >= 0.0f && s.bias_scale < 1e3f))
    throw std::invalid_argument("bias must be in [0, 1000)");
  if (!(s.contour_t >= -1.0f && s.contour_t <= 1.0f))
    throw std::invalid_argument("contour t must be in [-1, 1]");
  if (!(s.kernel_threshold >= 1.0f && s.kernel_threshold <= 4096.0f))
    throw std::invalid_argument("kernel threshold tk must be in [1, 4096] texels");
  if (!(s.blend_width >= 0.0f && s.blend_width <= 0.5f))
    throw std::invalid_argument("blend width beta must be in [0, 0.5]");
  if (!(s.s_min > 0.0f && s.s_min <= 1e4f)) throw std::invalid_argument("s_min must be in (0, 10000] pixels");
  if (s.pattern_size != 2 && s.pattern_size != 4 && s.pattern_size != 8 && s.pattern_size != 16)
    throw std::invalid_argument("pattern_size must be 2, 4, 8 or 16, got " + std::to_string(s.pattern_size));
  if (s.light_split < 0 || s.light_split > kMaxLightSplit)
    throw std::invalid_argument("light_split must be 0 (automatic) to " + std::to_string(kMaxLightSplit) +
                                " parts per axis, got " + std::to_string(s.light_split));
  if (s.light_samples < 1 || s.light_samples > 65536)
    throw std::invalid_argument("light_samples must be in [1, 65536], got " + std::to_string(s.light_samples));
}

RenderResult Renderer::render(const Scene& scene, const Camera& camera, const RenderSettings& s) {
  validate(camera);
  check_limits(camera, s);
  scene.check_references();
  glGetError();  // start clean: a stale error must not be blamed on this frame

  RenderResult r;
  r.width = camera.width;
  r.height = camera.height;
  const int w = int(camera.width), h = int(camera.height);
  if (scene.instances().empty()) r.warnings.push_back("the scene is empty: rendering black");
  if (scene.lights().empty()) r.warnings.push_back("the scene has no lights: rendering black");

  const auto t0 = std::chrono::steady_clock::now();
  const SyncStats sync = gpu_scene_.sync(scene);
  check_gl("scene upload");
  r.counters["upload_ms"] =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  r.counters["meshes_uploaded"] = sync.meshes_uploaded;
  r.counters["triangles_uploaded"] = double(sync.triangles_uploaded);
  r.counters["degenerate_triangles_skipped"] = sync.degenerate_skipped;
  r.counters["triangles"] = double(gpu_scene_.triangle_count());
  if (sync.degenerate_skipped)
    r.warnings.push_back(std::to_string(sync.degenerate_skipped) + " degenerate triangles skipped");

  gpu::FrameParams frame{};
  frame.view = camera.view;
  frame.view_proj = camera.projection * camera.view;
  const glm::mat4 inv_view = glm::inverse(camera.view);
  const bool ortho = std::abs(camera.projection[3][3] - 1.0f) < 1e-6f;
  frame.camera_pos = glm::vec4(glm::vec3(inv_view[3]), ortho ? 0.0f : 1.0f);
  frame.camera_dir = glm::vec4(-glm::normalize(glm::vec3(inv_view[2])), 0.0f);
  frame.size = glm::uvec4(camera.width, camera.height, scene.lights().size(), uint32_t(s.method));
  // eta of eq. (5): pixels per unit length at unit depth (per unit length
  // for orthographic cameras).
  frame.screen = glm::vec4(0.5f * float(camera.height) * camera.projection[1][1], 0.0f, 0.0f, 0.0f);
  glNamedBufferSubData(frame_ubo_.id(), 0, sizeof(frame), &frame);
  glBindBufferBase(GL_UNIFORM_BUFFER, ASSM_UBO_FRAME, frame_ubo_.id());
  glBindBufferBase(GL_UNIFORM_BUFFER, ASSM_UBO_LIGHT, light_ubo_.id());

  {
    TimedStage t(timers_, "gbuffer");
    gbuffer_.execute(scene, gpu_scene_, w, h);
  }
  check_gl("the G-buffer pass");
  shade_.clear(w, h);
  const bool screen_adaptive = s.method == Method::Adaptive && s.screen_adaptive;
  if (screen_adaptive) {
    TimedStage t(timers_, "discontinuity");
    discontinuity_.execute(gbuffer_.position(), gbuffer_.normal(), s.pattern_size);
  }
  const gl::Texture2D& discontinuity = screen_adaptive ? discontinuity_.discontinuity() : no_discontinuity_;

  const Bounds bounds = scene.bounds();
  uint32_t shadow_maps = 0, fitted_maps = 0;
  double fit_ratio_sum = 0.0;
  const bool soft = s.method == Method::Ssm || s.method == Method::Gbp06 || s.method == Method::Pcss ||
                    s.method == Method::Adaptive;
  // Soft methods need a power-of-two map for the HSM's mip chain.
  const int map_size = soft ? int(std::bit_ceil(unsigned(s.shadow_map_size))) : s.shadow_map_size;
  if (map_size != s.shadow_map_size)
    r.warnings.push_back("shadow map size rounded up to " + std::to_string(map_size) + " for the HSM");
  if (map_size > max_texture_size_) throw std::invalid_argument("shadow map too large for this GL");
  // The v-buffer of one light, or of one part of a split light.
  const auto light_v_buffer = [&](const Light& light, size_t li) -> const gl::Texture2D* {
    const bool shadowed = s.method != Method::None && light.cast_shadow;
    std::vector<ShadowFrustum> views = shadowed ? shadow_views(light, bounds, &camera) : std::vector<ShadowFrustum>{};
    // Soft methods need a light with a size; a point, spot or sun light of
    // size 0 casts hard shadows with any method.
    const bool sized = has_soft_shadows(light);
    const bool reference = s.method == Method::Reference && sized && light.type == LightType::Area;
    const Method method = s.method == Method::Reference && !reference ? Method::Adaptive : s.method;
    const bool soft_here = (soft || s.method == Method::Reference) && sized && !reference;
    if (s.fit_to_view && !reference && views.size() == 1 && views[0].cube_face < 0) {
      TimedStage t(timers_, "fit");
      const ReceiverWindow window = receiver_window_.execute(gbuffer_.position(), views[0]);
      const float before = views[0].half_extent;
      views[0] = fit_to_receivers(views[0], window, scene, soft_here ? occluder_extent(light) : glm::vec2(0.0f));
      fit_ratio_sum += double(views[0].half_extent / before);
      ++fitted_maps;
    }
    if (s.method == Method::Reference && sized && !reference)
      r.warnings.push_back("light '" + light.name + "': REFERENCE renders area lights only; ADAPTIVE used");
    const auto params = [&](const ShadowFrustum& f) {
      gpu::LightParams lp = make_light_params(light, f, shadowed, soft_here ? map_size : s.shadow_map_size,
                                              s.bias_scale, s.contour_t, int(s.integral));
      lp.adaptive = glm::vec4(s.light_adaptive ? s.kernel_threshold : 0.0f, s.blend_width,
                              screen_adaptive ? s.s_min : 0.0f, float(s.pattern_size));
      glNamedBufferSubData(light_ubo_.id(), 0, sizeof(lp), &lp);
      return lp;
    };
    const gl::Texture2D* v_buffer = nullptr;
    if (views.empty()) {
      params(ShadowFrustum{});  // unshadowed: the pass writes 1 everywhere
      TimedStage t(timers_, "visibility");
      hard_visibility_.clear(w, h);
      hard_visibility_.execute(gbuffer_.position(), gbuffer_.normal(), no_shadow_map_);
      v_buffer = &hard_visibility_.v_buffer();
    } else if (reference) {
      params(views[0]);
      if (!reference_) reference_ = std::make_unique<ReferencePass>();
      TimedStage t(timers_, "visibility");
      reference_->execute(scene, gpu_scene_, light, bounds, gbuffer_.position(), gbuffer_.normal(),
                          light_ubo_.id(),
                          {s.light_samples, s.shadow_map_size, s.bias_scale, int(s.integral), s.fit_to_view});
      params(views[0]);  // the centre's again, for shading
      v_buffer = &reference_->v_buffer();
      shadow_maps += uint32_t(s.light_samples);
    } else {
      if (soft_here) soft_buffers_.clear(w, h);
      else hard_visibility_.clear(w, h);
      uint32_t gaps = 0;
      // One view per shadow map (six cube faces for a point light), each
      // shading the receivers it owns.
      for (size_t vi = 0; vi < views.size(); ++vi) {
        const gpu::LightParams lp = params(views[vi]);
        {
          TimedStage t(timers_, "shadow_map");
          shadow_map_.execute(scene, gpu_scene_, soft_here ? map_size : s.shadow_map_size);
          ++shadow_maps;
        }
        const gl::Texture2D& map = shadow_map_.shadow_map();
        if (soft_here) {
          {
            TimedStage t(timers_, "hsm");
            hsm_.execute(map);
          }
          {
            TimedStage t(timers_, "selection");
            selection_.execute(int(method), gbuffer_.position(), gbuffer_.normal(), map, hsm_.hsm(),
                               discontinuity, soft_buffers_, penumbra_list_);
          }
          const PenumbraCounts counts = penumbra_list_.counts();
          r.counters["packed_pixels"] += counts.packed_pixels;
          r.counters["dense_blocks"] += counts.dense_blocks;
          r.counters["skipped_pixels"] += counts.gaps;
          gaps += counts.gaps;
          {
            TimedStage t(timers_, "visibility");
            soft_visibility_.execute(int(method), gbuffer_.position(), gbuffer_.normal(), map, hsm_.hsm(),
                                     penumbra_list_, soft_buffers_);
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
      }
      if (soft_here && screen_adaptive && gaps > 0) {  // nothing skipped: nothing to fill
        TimedStage t(timers_, "pull_push");
        pull_push_.execute(soft_buffers_.v_buffer, soft_buffers_.weight);
      }
      if (soft_here && s.want_debug && r.debug.empty()) {
        read_texture(soft_buffers_.debug, GL_RGBA, 4, r.debug);
        flip_rows(r.debug, size_t(w), size_t(h), 4);
      }
      v_buffer = soft_here ? &soft_buffers_.v_buffer : &hard_visibility_.v_buffer();
    }
    return v_buffer;
  };

  for (size_t li = 0; li < scene.lights().size(); ++li) {
    const Light& light = scene.lights()[li];
    // Section 8: the paper's visibility from several smaller parts of a large
    // light, each with its own shadow map, for less of the single light
    // sample approximation (the baselines keep one map per light).
    std::vector<Light> parts{light};
    // The plain area integral measures the light as a whole, so only the
    // irradiance-weighted one (whose parts add up) splits.
    if (s.light_split != 1 && (s.method == Method::Ssm || s.method == Method::Adaptive) &&
        s.integral == Integral::Weighted && light.cast_shadow && can_split(light)) {
      glm::ivec2 n(s.light_split);
      if (s.light_split == 0) {
        ShadowFrustum f = fit_shadow_frustum(light, bounds, &camera);
        if (s.fit_to_view && f.valid)
          f = fit_to_receivers(f, receiver_window_.execute(gbuffer_.position(), f), scene, occluder_extent(light));
        n = automatic_split(light, f, scene);
      }
      parts = split_area_light(light, n.x, n.y);
    }
    const bool split = parts.size() > 1;
    if (split) light_shade_.clear(w, h);
    const gl::Texture2D* v_buffer = nullptr;
    for (const Light& part : parts) {
      v_buffer = light_v_buffer(part, li);
      TimedStage t(timers_, "shade");
      shade_.accumulate(gbuffer_.position(), gbuffer_.normal(), gbuffer_.albedo(), *v_buffer);
      if (split) light_shade_.accumulate(gbuffer_.position(), gbuffer_.normal(), gbuffer_.albedo(), *v_buffer);
    }
    r.counters["light_parts"] += double(parts.size());
    r.light_names.push_back(light.name);
    std::vector<float>& v = r.light_visibility.emplace_back();
    if (split) {
      // The parts' shadowed over unshadowed irradiance, as the Visibility pass.
      std::vector<float> weights;
      read_texture(light_shade_.weights(), GL_RG, 2, weights);
      v.resize(weights.size() / 2);
      for (size_t i = 0; i < v.size(); ++i)
        v[i] = weights[2 * i + 1] > 0.0f ? std::min(weights[2 * i] / weights[2 * i + 1], 1.0f) : 1.0f;
    } else {
      read_texture(*v_buffer, GL_RED, 1, v);
    }
    flip_rows(v, size_t(w), size_t(h), 1);
    check_gl("the light passes");
  }
  r.counters["shadow_maps"] = shadow_maps;
  // How much of each fitted map's width the receivers kept (1: none cut).
  r.counters["fitted_maps"] = fitted_maps;
  if (fitted_maps) r.counters["fit_ratio"] = fit_ratio_sum / fitted_maps;
  r.counters["lights"] = double(scene.lights().size());

  const auto t1 = std::chrono::steady_clock::now();
  std::vector<float> position, weights;
  read_texture(shade_.radiance(), GL_RGBA, 4, r.combined);
  read_texture(shade_.weights(), GL_RG, 2, weights);
  read_texture(gbuffer_.position(), GL_RGBA, 4, position);
  if (s.want_normal) read_texture(gbuffer_.normal(), GL_RGB, 3, r.normal);
  check_gl("read-back");
  r.gpu_ms = timers_.collect();
  r.stage_ms = timers_.take_stage_ms();

  const size_t n = size_t(w) * size_t(h);
  r.visibility.resize(n);
  if (s.want_depth) r.depth.resize(n);
  if (s.want_position) r.position.resize(3 * n);
  size_t covered = 0;
  for (size_t i = 0; i < n; ++i) {
    const float coverage = position[4 * i + 3];
    r.combined[4 * i + 3] = coverage;
    const float num = weights[2 * i], den = weights[2 * i + 1];
    r.visibility[i] = den > 0.0f ? std::min(num / den, 1.0f) : 1.0f;
    covered += coverage > 0.0f;
    if (s.want_position)
      for (int c = 0; c < 3; ++c) r.position[3 * i + size_t(c)] = position[4 * i + size_t(c)];
    if (s.want_depth) {
      const glm::vec4 p(position[4 * i], position[4 * i + 1], position[4 * i + 2], 1.0f);
      r.depth[i] = coverage > 0.0f ? -(camera.view * p).z : 1e10f;
    }
  }
  flip_rows(r.combined, size_t(w), size_t(h), 4);
  flip_rows(r.visibility, size_t(w), size_t(h), 1);
  if (s.want_depth) flip_rows(r.depth, size_t(w), size_t(h), 1);
  if (s.want_normal) flip_rows(r.normal, size_t(w), size_t(h), 3);
  if (s.want_position) flip_rows(r.position, size_t(w), size_t(h), 3);
  if (s.want_debug && r.debug.empty()) r.debug.assign(n * 4, 0.0f);
  r.counters["pixels"] = double(n);
  r.counters["covered_pixels"] = double(covered);
  r.counters["readback_ms"] =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t1).count();
  return r;
}

}  // namespace assm::render
