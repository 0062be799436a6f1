#include "render/renderer.h"

#include "core/half_float.h"
#include "core/large_buffer.h"
#include "core/light_frustum.h"
#include "core/light_split.h"
#include "core/shadow_fit.h"
#include "cpu/passes.h"
#include "render/driver_workarounds.h"
#include "render/light_params.h"
#include "render/renderer_frame.h"

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <atomic>
#include <bit>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

namespace assm::render {
namespace {

// Frame memory the renderer allocates per camera pixel (G-buffer with its
// facet normals, v-buffer, accumulators), used to refuse absurd sizes before
// the driver does.
constexpr double kBytesPerPixel = 16 + 8 + 8 + 8 + 4 + 4 + 16 + 8;
// Frame buffers for at most 2^25 pixels, which 8K UHD (7680x4320) fits; a
// larger frame would take minutes on a software rasteriser and tens of GiB
// of process memory with its read-backs.
constexpr double kMaxFrameBytes = double(1u << 25) * kBytesPerPixel;

std::string gib(double bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f GiB", bytes / double(1u << 30));
  return text;
}

}  // namespace

ShadowMapData CapturedLight::shadow_map_data() const {
  ShadowMapData sm;
  sm.resolution = resolution;
  sm.tan_half = params.frustum_tan;
  sm.orthographic = params.orthographic > 0.0f;
  sm.depth = shadow_map;
  return sm;
}

Receiver CapturedLight::receiver(const glm::vec3& p, const glm::vec3& n, const glm::vec3& facet) const {
  return light_space_receiver(params, p, n, facet);
}

Renderer::Renderer() {
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_texture_size_);
  glGetIntegerv(GL_MAX_FRAMEBUFFER_WIDTH, &max_fb_width_);
  glGetIntegerv(GL_MAX_FRAMEBUFFER_HEIGHT, &max_fb_height_);
  software_gl_ = is_software_rasteriser(reinterpret_cast<const char*>(glGetString(GL_RENDERER)));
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
                                std::to_string(camera.height) + " needs more than " + gib(kMaxFrameBytes) +
                                " of frame buffers");
  validate(s);
  if (s.shadow_map_size > max_texture_size_)
    throw std::invalid_argument("shadow_map_size must be at most this GL's " + std::to_string(max_texture_size_) +
                                " texels, got " + std::to_string(s.shadow_map_size));
}

const cpu::TileRunner& Renderer::runner(int threads) {
  const int wanted = threads > 0 ? threads : cpu::TileRunner::all_cores();
  if (!runner_ || runner_->threads() != wanted) runner_ = std::make_unique<cpu::TileRunner>(wanted);
  return *runner_;
}

ReceiverWindow Renderer::receiver_window(const Frame& f, const ShadowFrustum& view) {
  if (f.cpu) return cpu::receiver_window(g_, view, *runner_, f.token);
  return receiver_window_.execute(gbuffer_.position(), view);
}

gpu::FrameParams frame_params(const Camera& camera) {
  gpu::FrameParams frame{};
  frame.view = camera.view;
  frame.view_proj = camera.projection * camera.view;
  const glm::mat4 inv_view = glm::inverse(camera.view);
  const bool ortho = std::abs(camera.projection[3][3] - 1.0f) < 1e-6f;
  frame.camera_pos = glm::vec4(glm::vec3(inv_view[3]), ortho ? 0.0f : 1.0f);
  frame.camera_dir = glm::vec4(-glm::normalize(glm::vec3(inv_view[2])), 0.0f);
  frame.size = glm::uvec4(camera.width, camera.height, 0, 0);
  // eta of eq. (5): pixels per unit length at unit depth (per unit length
  // for orthographic cameras).
  frame.screen = glm::vec4(0.5f * float(camera.height) * camera.projection[1][1], 0.0f, 0.0f, 0.0f);
  return frame;
}

void Renderer::read_gbuffer(const Frame& f) {
  TimedStage t(timers_, "readback_gbuffer");
  g_.width = f.w;
  g_.height = f.h;
  read_texture(gbuffer_.position(), GL_RGBA, 4, g_.position);
  read_half_texture(gbuffer_.normal(), g_.normal, f.token);
  read_half_texture(gbuffer_.facet(), g_.facet, f.token);
  read_half_texture(gbuffer_.albedo(), g_.albedo, f.token);
  check_gl("the G-buffer read-back");
}

// An RGBA16F target read back as it is stored and widened on the cores
// (core/half_float.h): llvmpipe's own conversion to GL_FLOAT is most of
// such a read-back's time. The same floats, exactly.
void Renderer::read_half_texture(const gl::Texture2D& t, std::vector<glm::vec4>& out, const FrameToken& token) {
  static_assert(sizeof(glm::vec4) == 4 * sizeof(float));  // widened into as packed floats
  const size_t w = size_t(t.width()), n = w * size_t(t.height());
  reserve_large(half_texels_, 4 * n);
  half_texels_.resize(4 * n);
  glGetTextureImage(t.id(), 0, GL_RGBA, GL_HALF_FLOAT, GLsizei(half_texels_.size() * sizeof(std::uint16_t)),
                    half_texels_.data());
  reserve_large(out, n);
  out.resize(n);
  runner_->for_each(
      t.height(),
      [&](int y0, int y1) {
        const size_t a = size_t(y0) * w, b = size_t(y1) * w;
        widen_halves(half_texels_.data() + 4 * a, &out[a].x, 4 * (b - a));
      },
      token);
}

RenderResult Renderer::render(const Scene& scene, const Camera& camera, const RenderSettings& s, FrameToken token) {
  validate(camera);
  check_limits(camera, s);
  scene.check_references();
  glGetError();  // start clean: a stale error must not be blamed on this frame
  token.check();
  timers_.set_wall_times(s.stage_times);

  RenderResult r;
  Frame f(scene, camera, s, r, token);
  begin_frame(f);
  upload_scene(f);
  gbuffer(f);
  for (size_t li = 0; li < scene.lights().size(); ++li) light(f, li);
  finish(f);
  token.set_step(1.0, 1.0);
  return r;
}

void Renderer::begin_frame(Frame& f) {
  const RenderSettings& s = f.s;
  RenderResult& r = f.r;
  r.width = f.camera.width;
  r.height = f.camera.height;
  f.w = int(f.camera.width);
  f.h = int(f.camera.height);
  f.cpu = s.device == Backend::Cpu || (s.device == Backend::Auto && software_gl_);
  r.backend = f.cpu ? Backend::Cpu : Backend::Gpu;
  // A software GL's rasterisation neither scales with its threads nor comes
  // without a read-back: the cores rasterise the G-buffer and the maps
  // (cpu/gbuffer_raster.h, cpu/map_raster.h), for both backends.
  f.raster_on_cores = s.raster_device == Backend::Cpu || (s.raster_device == Backend::Auto && software_gl_);
  r.raster_backend = f.raster_on_cores ? Backend::Cpu : Backend::Gpu;
  if (f.cpu || f.raster_on_cores) r.counters["threads"] = runner(s.threads).threads();
  if (f.scene.instances().empty()) r.warnings.push_back("the scene is empty: rendering black");
  if (f.scene.lights().empty()) r.warnings.push_back("the scene has no lights: rendering black");
  f.bounds = f.scene.bounds();
  f.soft = s.method == Method::Ssm || s.method == Method::Gbp06 || s.method == Method::Pcss ||
           s.method == Method::Adaptive;
  f.screen_adaptive = s.method == Method::Adaptive && s.screen_adaptive;
  // Soft methods need a power-of-two map for the HSM's mip chain.
  f.map_size = f.soft ? int(std::bit_ceil(unsigned(s.shadow_map_size))) : s.shadow_map_size;
  if (f.map_size != s.shadow_map_size)
    r.warnings.push_back("shadow map size rounded up to " + std::to_string(f.map_size) + " for the HSM");
  if (f.map_size > max_texture_size_) throw std::invalid_argument("shadow map too large for this GL");
}

void Renderer::upload_scene(Frame& f) {
  RenderResult& r = f.r;
  const auto t0 = std::chrono::steady_clock::now();
  // GL draws nothing where the cores rasterise: the meshes are counted,
  // not uploaded (a mesh of a million triangles: 0.72 s to upload, 0.03 s
  // to count; docs/performance.md, "The first frame of a process").
  const SyncStats sync = gpu_scene_.sync(f.scene, !f.raster_on_cores);
  check_gl("scene upload");
  r.counters["upload_ms"] =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  r.counters["meshes_uploaded"] = sync.meshes_uploaded;
  r.counters["triangles_uploaded"] = double(sync.triangles_uploaded);
  r.counters["degenerate_triangles_skipped"] = sync.degenerate_skipped;
  r.counters["triangles"] = double(gpu_scene_.triangle_count());
  if (sync.degenerate_skipped)
    r.warnings.push_back(std::to_string(sync.degenerate_skipped) + " degenerate triangles skipped");
}

void Renderer::gbuffer(Frame& f) {
  gpu::FrameParams frame = frame_params(f.camera);
  frame.size.z = uint32_t(f.scene.lights().size());
  frame.size.w = uint32_t(f.s.method);
  glNamedBufferSubData(frame_ubo_.id(), 0, sizeof(frame), &frame);
  glBindBufferBase(GL_UNIFORM_BUFFER, ASSM_UBO_FRAME, frame_ubo_.id());
  glBindBufferBase(GL_UNIFORM_BUFFER, ASSM_UBO_LIGHT, light_ubo_.id());
  frame_params_ = frame;
  if (f.raster_on_cores) {
    TimedStage t(timers_, "gbuffer");
    gbuffer_cpu_.execute(f.scene, frame, f.w, f.h, g_, *runner_, f.token);
    if (!f.cpu) gbuffer_.upload(g_);  // the GPU backend's passes sample it
  } else {
    TimedStage t(timers_, "gbuffer");
    gbuffer_.execute(f.scene, gpu_scene_, f.w, f.h);
  }
  check_gl("the G-buffer pass");
  const int radius = discontinuity_radius(f.s.pattern_size);
  if (f.cpu) {
    if (!f.raster_on_cores) read_gbuffer(f);
    surface_reconstruction_cpu_.begin_frame();  // a new G-buffer: the lattices' stencils are found again
    shade_cpu_.clear(g_.pixels());
    if (f.screen_adaptive) {
      TimedStage t(timers_, "discontinuity");
      f.discontinuity_cpu = &discontinuity_cpu_.execute(g_, f.camera.view, radius, *runner_, f.token);
    }
  } else {
    shade_.clear(f.w, f.h);
    if (f.screen_adaptive) {
      TimedStage t(timers_, "discontinuity");
      discontinuity_.execute(gbuffer_.position(), gbuffer_.normal(), radius);
    }
    f.discontinuity = f.screen_adaptive ? &discontinuity_.discontinuity() : &no_discontinuity_;
  }
}

void Renderer::finish(Frame& f) {
  RenderResult& r = f.r;
  const RenderSettings& s = f.s;
  const auto t1 = std::chrono::steady_clock::now();
  const size_t n = size_t(f.w) * size_t(f.h);
  // The CPU backend's buffers are read in place; the GPU's are read back.
  std::vector<glm::vec4> gpu_position, gpu_radiance, gpu_normal;
  std::vector<glm::vec2> gpu_weights;
  if (!f.cpu) {
    read_texture(shade_.radiance(), GL_RGBA, 4, gpu_radiance);
    read_texture(shade_.weights(), GL_RG, 2, gpu_weights);
    read_texture(gbuffer_.position(), GL_RGBA, 4, gpu_position);
    if (s.want_normal) read_texture(gbuffer_.normal(), GL_RGBA, 4, gpu_normal);
    check_gl("read-back");
  }
  const std::vector<glm::vec4>& position = f.cpu ? g_.position : gpu_position;
  const std::vector<glm::vec4>& radiance = f.cpu ? shade_cpu_.radiance : gpu_radiance;
  const std::vector<glm::vec4>& normal = f.cpu ? g_.normal : gpu_normal;
  const std::vector<glm::vec2>& weights = f.cpu ? shade_cpu_.weights : gpu_weights;
  r.gpu_ms = timers_.collect();
  r.stage_ms = timers_.take_stage_ms();

  const auto image = [](std::vector<float>& v, size_t size) {
    reserve_large(v, size);
    v.resize(size);
  };
  image(r.combined, 4 * n);
  image(r.visibility, n);
  if (s.want_depth) image(r.depth, n);
  if (s.want_position) image(r.position, 3 * n);
  if (s.want_normal) image(r.normal, 3 * n);
  // GL's row y (bottom first) written at once into its result_row; rows in
  // parallel on the CPU backend.
  std::atomic<size_t> covered{0};
  const auto rows = [&](int y0, int y1) {
    size_t c = 0;
    for (int y = y0; y < y1; ++y) {
      const size_t from = size_t(y) * size_t(f.w), to = size_t(result_row(s, y, f.h)) * size_t(f.w);
      for (size_t x = 0; x < size_t(f.w); ++x) {
        const size_t i = from + x, o = to + x;
        const float coverage = position[i].w;
        for (int k = 0; k < 3; ++k) r.combined[4 * o + size_t(k)] = radiance[i][k];
        r.combined[4 * o + 3] = coverage;
        r.visibility[o] = weights[i].y > 0.0f ? std::min(weights[i].x / weights[i].y, 1.0f) : 1.0f;
        c += coverage > 0.0f;
        for (int k = 0; k < 3; ++k) {
          if (s.want_position) r.position[3 * o + size_t(k)] = position[i][k];
          if (s.want_normal) r.normal[3 * o + size_t(k)] = normal[i][k];
        }
        if (s.want_depth)
          r.depth[o] = coverage > 0.0f ? -(f.camera.view * glm::vec4(glm::vec3(position[i]), 1.0f)).z : 1e10f;
      }
    }
    covered += c;
  };
  if (f.cpu) {
    runner_->for_each(f.h, rows, f.token);
  } else {
    rows(0, f.h);
  }
  if (s.want_debug && r.debug.empty()) r.debug.assign(n * 4, 0.0f);
  r.counters["shadow_maps"] = f.shadow_maps;
  // How much of each fitted map's width the receivers kept (1: none cut).
  r.counters["fitted_maps"] = f.fitted_maps;
  if (f.fitted_maps) r.counters["fit_ratio"] = f.fit_ratio_sum / f.fitted_maps;
  r.counters["lights"] = double(f.scene.lights().size());
  r.counters["pixels"] = double(n);
  r.counters["covered_pixels"] = double(covered.load());
  r.counters["readback_ms"] =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t1).count();
}

}  // namespace assm::render
