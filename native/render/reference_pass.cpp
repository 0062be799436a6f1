#include "render/reference_pass.h"

#include "gl/program.h"
#include "render/hard_visibility_pass.h"
#include "render/light_params.h"
#include "shaders/gpu_types.h"

#include <glm/geometric.hpp>

#include <array>
#include <cmath>
#include <numbers>
#include <random>

namespace assm::render {

std::vector<glm::vec2> light_sample_points(const Light& light, int count) {
  const glm::vec2 half = 0.5f * area_light_extent(light);
  const bool round = light.shape == AreaShape::Disk || light.shape == AreaShape::Ellipse;
  const int n = std::max(1, int(std::ceil(std::sqrt(double(count)))));
  std::mt19937 rng(12345);
  std::uniform_real_distribution<float> jitter(0.0f, 1.0f);
  std::vector<glm::vec2> points;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const glm::vec2 unit((float(i) + jitter(rng)) / float(n) * 2.0f - 1.0f,
                           (float(j) + jitter(rng)) / float(n) * 2.0f - 1.0f);
      // Round lights are shaded as a regular polygon of the same area
      // (lighting.glsl): keep the points inside it.
      if (round) {
        const float N = ASSM_ELLIPSE_VERTICES, k = std::sqrt(2.0f * float(std::numbers::pi) / (N * std::sin(2.0f * float(std::numbers::pi) / N)));
        const float a = std::atan2(unit.y, unit.x), sector = 2.0f * float(std::numbers::pi) / N;
        const float local = std::fmod(a + 2.0f * float(std::numbers::pi), sector) - 0.5f * sector;
        if (glm::length(unit) * std::cos(local) > k * std::cos(0.5f * sector)) continue;
      }
      points.push_back(unit * half);
    }
  if (points.empty()) points.emplace_back(0.0f);
  return points;
}

ReferenceSample reference_sample(const Light& light, glm::vec2 q, const Bounds& bounds, const Scene& scene,
                                 bool fit_to_view, const std::function<ReceiverWindow(const ShadowFrustum&)>& window) {
  ReferenceSample out{light, {}};
  const glm::vec3 ax = glm::normalize(glm::vec3(light.world[0]));
  const glm::vec3 ay = glm::normalize(glm::vec3(light.world[1]));
  out.light.world[3] = glm::vec4(glm::vec3(light.world[3]) + q.x * ax + q.y * ay, 1.0f);
  const ShadowFrustum scene_fit = fit_shadow_frustum(out.light, bounds);
  if (!scene_fit.valid) return out;
  out.views = {scene_fit};
  float receivers_tan = bounds_tan(scene_fit, bounds);
  if (fit_to_view) {
    const ReceiverWindow w = window(scene_fit);
    receivers_tan = w.widest();
    out.views[0] = fit_to_receivers(scene_fit, w, scene, glm::vec2(0.0f));
  }
  add_rim_view(out.views, scene_fit, out.light, receivers_tan);
  return out;
}

ReferencePass::ReferencePass()
    : accumulate_(gl::make_compute_program("reference.comp")),
      resolve_(gl::make_compute_program("reference.comp", {{"ASSM_RESOLVE", "1"}})) {}

void ReferencePass::execute(const Scene& scene, const GpuScene& gpu, const Light& light, const Bounds& bounds,
                            const gl::Texture2D& position, const gl::Texture2D& normal, const gl::Texture2D& facet,
                            GLuint light_ubo, const ReferenceSettings& s, const FrameToken& token,
                            const ReferenceMapSource& maps) {
  const int w = position.width(), h = position.height();
  if (!accum_ || accum_.width() != w || accum_.height() != h) {
    accum_ = gl::Texture2D(GL_RG32F, w, h);
    v_buffer_ = gl::Texture2D(GL_R32F, w, h);
  }
  const float zero[4] = {0, 0, 0, 0};
  glClearTexImage(accum_.id(), 0, GL_RG, GL_FLOAT, zero);
  const std::vector<glm::vec2> samples = light_sample_points(light, s.samples);
  // At most two sample maps queued: before each map, wait for the one two
  // back (a fence, not glFinish, so the GL never drains), then check the
  // cancel flag. A cancel then waits for at most two maps.
  std::array<gl::Fence, 2> in_flight;
  for (size_t k = 0; k < samples.size(); ++k) {
    const glm::vec2 q = samples[k];
    in_flight[k % 2].wait();
    token.check();
    token.report(double(k) / double(samples.size()));
    const ReferenceSample sample = reference_sample(light, q, bounds, scene, s.fit_to_view, [&](const ShadowFrustum& v) {
      return receiver_window_.execute(position, v);
    });
    const Light& at = sample.light;
    const std::vector<ShadowFrustum>& views = sample.views;
    for (const ShadowFrustum& f : views) {
      const gpu::LightParams lp = make_light_params(at, f, true, s.shadow_map_size, s.bias_scale, 0.0f, s.integral);
      glNamedBufferSubData(light_ubo, 0, sizeof(lp), &lp);
      const gl::Texture2D* map = &shadow_map_.shadow_map();
      if (maps) {
        map = &maps(lp, s.shadow_map_size);
      } else {
        shadow_map_.execute(scene, gpu, s.shadow_map_size);
      }
      glUseProgram(accumulate_.id());
      glBindTextureUnit(ASSM_TEX_POSITION, position.id());
      glBindTextureUnit(ASSM_TEX_NORMAL, normal.id());
      glBindTextureUnit(ASSM_TEX_FACET, facet.id());
      glBindTextureUnit(ASSM_TEX_SHADOW_MAP, map->id());
      glBindImageTexture(ASSM_IMG_REFERENCE_SUMS, accum_.id(), 0, GL_FALSE, 0, GL_READ_WRITE, GL_RG32F);
      dispatch_pixels(w, h);
      glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT);
    }
    in_flight[k % 2] = gl::Fence::insert();
  }
  glUseProgram(resolve_.id());
  glBindImageTexture(ASSM_IMG_REFERENCE_SUMS, accum_.id(), 0, GL_FALSE, 0, GL_READ_ONLY, GL_RG32F);
  glBindImageTexture(ASSM_IMG_V_BUFFER, v_buffer_.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32F);
  dispatch_pixels(w, h);
  glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT);
}

}  // namespace assm::render
