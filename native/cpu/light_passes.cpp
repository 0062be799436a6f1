// The CPU backend's passes other than the soft visibility: HSM, receiver
// window, discontinuity buffer, hard shadows and shading.
#include "core/lambert_sum.h"
#include "core/large_buffer.h"
#include "core/lighting.h"
#include "core/screen_selection.h"
#include "cpu/passes.h"
#include "render/light_params.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <mutex>
#include <numbers>
#include <span>

namespace assm::cpu {
namespace {

// f(i) for every pixel, in runs of whole rows: these passes cost about the
// same per pixel, so they need no tiles' balancing, and whole rows stream
// the G-buffer (an 8x8 tile reads two cache lines per row of each buffer).
template <class F>
void for_each_pixel(const GBuffer& g, const TileRunner& run, const FrameToken& token, F&& f) {
  run.for_each(
      g.height,
      [&](int y0, int y1) {
        for (size_t i = size_t(y0) * size_t(g.width), end = size_t(y1) * size_t(g.width); i < end; ++i) f(i);
      },
      token);
}

// f(i, e) at each covered pixel i that want(i) picks, e the light's
// unshadowed irradiance there: the pixels of a band are gathered so that
// an area light's polygon is summed for a vector of them at a time (the
// shading's cost was that sum, pixel by pixel).
template <class Want, class F>
void for_each_irradiance(const GBuffer& g, const gpu::LightParams& light, const TileRunner& run,
                         const FrameToken& token, const Want& want, const F& f) {
  run.for_each(
      g.height,
      [&](int y0, int y1) {
        constexpr size_t kChunk = ReceiverLanes::kCapacity;
        std::array<glm::vec3, kChunk> p, n, e;
        std::array<size_t, kChunk> at;
        size_t k = 0;
        const auto flush = [&] {
          unshadowed_irradiance(light, std::span(p.data(), k), std::span(n.data(), k), std::span(e.data(), k));
          for (size_t j = 0; j < k; ++j) f(at[j], e[j]);
          k = 0;
        };
        for (size_t i = size_t(y0) * size_t(g.width), end = size_t(y1) * size_t(g.width); i < end; ++i) {
          if (!(g.position[i].w > 0.0f) || !want(i)) continue;
          p[k] = glm::vec3(g.position[i]), n[k] = glm::vec3(g.normal[i]), at[k] = i;
          if (++k == kChunk) flush();
        }
        flush();
      },
      token);
}

}  // namespace

void VBuffer::clear(size_t pixels, bool debug_too) {
  reserve_large(v, pixels);
  reserve_large(weight, pixels);
  reserve_large(lattice, pixels);
  if (debug_too) reserve_large(debug, pixels);
  v.assign(pixels, 1.0f);
  weight.assign(pixels, 1.0f);
  lattice.assign(pixels, int16_t(ASSM_NO_LATTICE));
  debug.assign(debug_too ? pixels : 0, glm::vec4(0.0f));
}

void ShadeBuffers::clear(size_t pixels) {
  reserve_large(radiance, pixels);
  reserve_large(weights, pixels);
  radiance.assign(pixels, glm::vec4(0.0f));
  weights.assign(pixels, glm::vec2(0.0f));
}

void PullPushPass::execute(VBuffer& v, int width, int height, glm::ivec2 origin, const TileRunner& run,
                           const FrameToken& token) {
  pyramid_.run(v.v, v.weight, width, height, origin,
               [&](int rows, const std::function<void(int, int)>& f) { run.for_each(rows, f, token); });
}

void SurfaceReconstructionPass::begin_frame() {
  if (++frame_ == 0) {  // wrapped: no stamp may match a frame before
    std::fill(stamp_.begin(), stamp_.end(), 0u);
    frame_ = 1;
  }
}

uint64_t SurfaceReconstructionPass::execute(const GBuffer& g, const gpu::FrameParams& frame, VBuffer& v, bool keep,
                                           const TileRunner& run, const FrameToken& token) {
  // Reads the samples of `v` and writes the copies, swapped in at the end.
  v_ = v.v;
  weight_ = v.weight;
  // Kept stencils take 40 bytes a pixel (with their stamps): up to 4M
  // pixels (168 MB); beyond, each part finds its own.
  constexpr size_t kMaxKeptPixels = size_t(1) << 22;
  keep = keep && g.pixels() <= kMaxKeptPixels;
  if (keep && stamp_.size() != g.pixels()) {
    reserve_large(stencils_, g.pixels());
    reserve_large(stamp_, g.pixels());
    stencils_.assign(g.pixels(), LatticeStencil{});
    stamp_.assign(g.pixels(), 0u);
  }
  const bool kept = stamp_.size() == g.pixels();
  const LatticeImage image{&g.position, &g.normal, &v.v, &v.weight, &frame};
  std::atomic<uint64_t> gaps{0};
  run.for_each(
      g.height,
      [&](int y0, int y1) {  // whole rows: they stream the G-buffer
        uint64_t left = 0;
        for (int y = y0; y < y1; ++y)
          for (int x = 0; x < g.width; ++x) {
            const size_t i = size_t(y) * size_t(g.width) + size_t(x);
            float value = 0.0f;
            const int k = v.lattice[i];
            if (k == ASSM_NO_LATTICE) {
              left += weight_[i] < 1.0f;
              continue;
            }
            const bool hit = kept && stamp_[i] == frame_ && stencils_[i].k == k;
            LatticeStencil found;
            if (!hit) found = lattice_stencil(image, k, x, y);
            if (!hit && keep) {
              stencils_[i] = found;
              stamp_[i] = frame_;
            }
            if (stencil_value(hit ? stencils_[i] : found, v.v, v.weight, value)) {
              v_[i] = value;
              weight_[i] = 1.0f;
            }
            left += weight_[i] < 1.0f;
          }
        gaps += left;
      },
      token);
  v.v.swap(v_);
  v.weight.swap(weight_);
  return gaps.load();
}

void build_hierarchy(ShadowMapHierarchy& h, bool levels, const TileRunner& run, const FrameToken& token) {
  // The buffers live on from map to map (a 2048^2 HSM is 43 MB): sized
  // once, then filled in place, row bands in parallel.
  const int r = h.map().resolution;
  Hsm& hsm = h.hsm;
  if (hsm.size.empty() || hsm.size[0] != r) {
    hsm = Hsm{};
    for (int n = r;; n = (n + 1) / 2) {
      hsm.size.push_back(n);
      hsm.level.emplace_back();
      if (n < r) {  // level 0 is the map's depths
        reserve_large(hsm.level.back(), size_t(n) * size_t(n));
        hsm.level.back().resize(size_t(n) * size_t(n));
      }
      if (n == 1) break;
    }
  }
  // Section 5.1 reads coarse levels as maps of their min depths: each is
  // written by the same pass that reduces its level, while its rows are in
  // the cache (level 0 is the map itself).
  if (levels) h.levels.resize(hsm.size.size());  // moves the map: references to it are taken after
  const ShadowMapData& map = h.map();
  hsm.map_depth = map.depth.data();
  if (levels) {
    for (int l = 1; l <= hsm.top(); ++l) {
      ShadowMapData& m = h.levels[size_t(l)];
      const int n = hsm.size[size_t(l)];
      m.resolution = n;
      m.tan_half = map.tan_half;
      m.orthographic = map.orthographic;
      reserve_large(m.depth, size_t(n) * size_t(n));
      m.depth.resize(size_t(n) * size_t(n));
    }
  }
  token.check();
  for (int l = 1; l <= hsm.top(); ++l) {
    const size_t n = size_t(hsm.size[size_t(l)]);
    run.for_each(
        int(n),
        [&](int j0, int j1) {
          reduce_hsm_rows(hsm, l, j0, j1);
          if (!levels) return;
          const std::vector<glm::vec2>& src = hsm.level[size_t(l)];
          std::vector<float>& dst = h.levels[size_t(l)].depth;
          for (size_t k = size_t(j0) * n; k < size_t(j1) * n; ++k) dst[k] = src[k].x;
        },
        token);
  }
}

ReceiverWindow receiver_window(const GBuffer& g, const ShadowFrustum& view, const TileRunner& run,
                               const FrameToken& token) {
  ReceiverWindow w;
  std::mutex merge;
  run.for_each(
      g.height,
      [&](int y0, int y1) {
        ReceiverWindow part;
        for (size_t i = size_t(y0) * size_t(g.width); i < size_t(y1) * size_t(g.width); ++i) {
          const glm::vec4 pos = g.position[i];
          const glm::vec3 q(view.view * glm::vec4(glm::vec3(pos), 1.0f));
          const float d = -q.z;
          if (!(pos.w > 0.0f && (view.orthographic || d > view.z_near))) continue;
          const glm::vec2 c = view.orthographic ? glm::vec2(q) : glm::vec2(q) / d;
          part.lo = glm::min(part.lo, c);
          part.hi = glm::max(part.hi, c);
          part.depth_max = std::max(part.depth_max, d);
        }
        const std::lock_guard lock(merge);
        w.lo = glm::min(w.lo, part.lo);
        w.hi = glm::max(w.hi, part.hi);
        w.depth_max = std::max(w.depth_max, part.depth_max);
      },
      token);
  return w;
}

const std::vector<uint8_t>& DiscontinuityPass::execute(const GBuffer& g, const glm::mat4& view, int radius,
                                                       const TileRunner& run, const FrameToken& token) {
  reserve_large(depth_, g.pixels());
  reserve_large(normal_, 3 * g.pixels());
  depth_.resize(g.pixels());
  normal_.resize(3 * g.pixels());
  const auto rows = [&](int n, const std::function<void(int, int)>& f) { run.for_each(n, f, token); };
  rows(g.height, [&](int y0, int y1) {
    for (size_t i = size_t(y0) * size_t(g.width); i < size_t(y1) * size_t(g.width); ++i) {
      const glm::vec4 pos = g.position[i];
      depth_[i] = pos.w > 0.0f ? -(view * glm::vec4(glm::vec3(pos), 1.0f)).z : 0.0f;
      for (int c = 0; c < 3; ++c) normal_[3 * i + size_t(c)] = g.normal[i][c];
    }
  });
  discontinuity_mask(depth_, normal_, g.width, g.height, radius, buffers_, rows);
  return buffers_.mask;
}

void hard_visibility(const GBuffer& g, const gpu::LightParams& light, const ShadowMapData* map,
                     std::vector<float>& v, const TileRunner& run, const FrameToken& token) {
  const bool ortho = light.orthographic > 0.0f;
  for_each_pixel(g, run, token, [&](size_t i) {
    const glm::vec4 pos4 = g.position[i];
    const glm::vec3 pos(pos4);
    if (pos4.w > 0.0f && !render::map_owns(light, pos)) return;  // another cube face's receiver
    float vis = 1.0f;
    if (pos4.w > 0.0f && map && light.shadowed > 0.0f) {
      const glm::vec3 n(g.normal[i]);
      const glm::vec3 to_light = ortho ? -glm::vec3(light.direction_shape)
                                       : glm::normalize(glm::vec3(light.position_type) - pos);
      const float cos_t = std::clamp(std::abs(glm::dot(n, to_light)), 0.05f, 1.0f);
      const float sin_t = std::sqrt(1.0f - cos_t * cos_t), tan_t = sin_t / cos_t;
      const float z_p0 = -(light.shadow_view * glm::vec4(pos, 1.0f)).z;
      const float texel = ortho ? light.texel_scale : light.texel_scale * z_p0;
      // Normal offset plus a slope-scaled depth bias (hard_visibility.comp).
      const glm::vec3 q = pos + n * (light.slope_bias * texel * sin_t);
      const glm::vec4 clip = light.shadow_view_proj * glm::vec4(q, 1.0f);
      const glm::vec3 ndc = glm::vec3(clip) / clip.w;
      const float z_p = -(light.shadow_view * glm::vec4(q, 1.0f)).z;
      const glm::vec3 f(g.facet[i]);
      if (!render::map_covers(light, pos)) {
        vis = render::uncovered_visibility(light, pos, n);
      } else if (f != n && !(glm::dot(f, to_light) > 0.0f)) {
        vis = 0.0f;  // the light centre is behind the facet's plane (Receiver::facet)
      } else if (clip.w > 0.0f) {  // the offset point may leave the map by a texel: clamped
        const int size = map->resolution;
        const int ti = std::clamp(int((ndc.x * 0.5f + 0.5f) * float(size)), 0, size - 1);
        const int tj = std::clamp(int((ndc.y * 0.5f + 0.5f) * float(size)), 0, size - 1);
        const float z_s = map->at(ti, tj);
        const float bias = light.slope_bias * texel * (1.0f + std::min(tan_t, 10.0f));
        vis = z_s < z_p - bias ? 0.0f : 1.0f;
      }
    }
    v[i] = vis;
  });
}

void reference_sums(const GBuffer& g, const gpu::LightParams& light, const ShadowMapData& map,
                    std::vector<glm::vec2>& sums, const TileRunner& run, const FrameToken& token) {
  const bool weighted = int(light.integral) == ASSM_INTEGRAL_WEIGHTED;
  for_each_pixel(g, run, token, [&](size_t i) {
    const glm::vec4 pos4 = g.position[i];
    const glm::vec3 pos(pos4);
    if (!(pos4.w > 0.0f) || !render::map_owns(light, pos)) return;  // the other map of a centre and its rim
    const glm::vec3 n(g.normal[i]), f(g.facet[i]);
    // The sample point is the light's centre (its map's origin).
    const glm::vec3 to_light = glm::vec3(light.position_type) - pos;
    const float d2 = glm::dot(to_light, to_light);
    const glm::vec3 l = to_light / std::sqrt(std::max(d2, 1e-20f));
    const float w = weighted ? std::max(glm::dot(n, l), 0.0f) * std::max(glm::dot(-l, glm::vec3(light.direction_shape)), 0.0f) /
                                   std::max(d2, 1e-20f)
                             : 1.0f;
    if (!(w > 0.0f)) return;  // adds (0, 0)
    float visible = 1.0f;
    if (weighted && !(glm::dot(f, to_light) > 0.0f)) {
      visible = 0.0f;  // behind the facet's plane: it lights the triangle's back (Receiver::facet)
    } else if (!render::map_covers(light, pos)) {
      visible = 0.0f;  // never counted lit unseen (uncovered_visibility)
    } else {
      // p as light_space_receiver places it, and the texel it projects to.
      const glm::dvec3 p(light.shadow_view * glm::vec4(pos, 1.0f));
      const glm::dvec2 c = map.image_coordinates(p);
      const double res = map.resolution;
      if (-p.z > 0.0 && c.x >= 0.0 && c.y >= 0.0 && c.x < res && c.y < res) {
        const int ti = int(c.x), tj = int(c.y);
        const double bias = soft_shadow_bias(light.bias_scale, light.frustum_tan, int(light.map_resolution),
                                               light.orthographic > 0.0f ? 1.0 : -p.z);
        // Most texels are no closer than p: occluded_by's depth test, before
        // its planes need the whole receiver. The texel p projects to is
        // often the mesh's own next facet, above the tangent plane but below
        // the facet's: occluded_by leaves it out, as it can hide no light
        // that reaches p.
        if (map.at(ti, tj) < -p.z - bias)
          visible = render::light_space_receiver(light, pos, n, f).occluded_by(map, ti, tj) ? 0.0f : 1.0f;
      }
    }
    sums[i] += glm::vec2(w * visible, w);
  });
}

void shade(const GBuffer& g, const gpu::LightParams& light, const std::vector<float>& v, ShadeBuffers& out,
           ShadeBuffers* also, const TileRunner& run, const FrameToken& token) {
  constexpr float kPi = std::numbers::pi_v<float>;
  for_each_irradiance(g, light, run, token, [](size_t) { return true; }, [&](size_t i, const glm::vec3& e) {
    const glm::vec3 albedo(g.albedo[i]);
    const glm::vec3 c = albedo / kPi * e * v[i];
    const float lum = luminance(e);
    for (ShadeBuffers* b : {&out, also}) {
      if (!b) continue;
      b->radiance[i] = glm::vec4(glm::vec3(b->radiance[i]) + c, 1.0f);
      b->weights[i] += glm::vec2(v[i] * lum, lum);
    }
  });
}

void shade_occlusion(const GBuffer& g, const gpu::LightParams& part, const std::vector<float>& v,
                     ShadeBuffers& out, ShadeBuffers& light_out, const TileRunner& run, const FrameToken& token) {
  constexpr float kPi = std::numbers::pi_v<float>;
  // A pixel lit by the whole part has nothing to take away.
  const auto shadowed = [&](size_t i) { return !(v[i] >= 1.0f); };
  for_each_irradiance(g, part, run, token, shadowed, [&](size_t i, const glm::vec3& e) {
    const float occluded = 1.0f - v[i];
    const glm::vec3 c = glm::vec3(g.albedo[i]) / kPi * e * occluded;
    const float lum = luminance(e) * occluded;
    for (ShadeBuffers* b : {&out, &light_out}) {
      b->radiance[i] = glm::vec4(glm::max(glm::vec3(b->radiance[i]) - c, glm::vec3(0.0f)), 1.0f);
      b->weights[i].x = std::max(b->weights[i].x - lum, 0.0f);
    }
  });
}

}  // namespace assm::cpu
