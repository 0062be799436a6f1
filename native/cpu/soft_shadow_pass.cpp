// Sections 3, 4, 5.1 and 5.2 per pixel on the CPU: the twin of
// penumbra_size.comp, penumbra_selection.comp and soft_visibility.comp, as
// one pass (the CPU needs no packed list: the tile scheduler balances the
// work), in two steps where section 5.2 reads s_scr around each pixel.
#include "core/large_buffer.h"
#include "core/screen_selection.h"
#include "cpu/passes.h"
#include "render/light_params.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <limits>
#include <type_traits>

namespace assm::cpu {
namespace {

// The pixels of a tile row whose kernels are refined from one start
// (KernelGroup): neighbours, whose kernels overlap.
constexpr int kRun = 16;

struct Pixel {
  float v = 1.0f;
  float weight = 1.0f;
  glm::vec4 debug{0.0f};
  bool computed = false, gap = false, pending = false;
  int lattice = ASSM_NO_LATTICE;  // section 5.2's surface lattice through the pixel
};

class SoftPixel {
 public:
  SoftPixel(const SoftInputs& in, const GBuffer& g)
      : in_(in), g_(g), light_(*in.light), sm_(in.map->map()), hsm_(in.map->hsm), shape_(render::light_shape(light_)) {
    tk_ = light_.kernel_threshold > 0.0f ? light_.kernel_threshold : 1e30;  // 0: section 5.1 off
    params_ = {tk_, light_.blend_width, light_.contour_t, Integral(int(light_.integral))};
  }

  // The pixel's receiver, constructed at `r`, and true where it goes on to
  // run(); false with px set where it does not: no receiver or not in the
  // map (`r` not constructed), or behind the light.
  bool receiver(const glm::vec4& pos, const glm::vec3& nw, const glm::vec3& fw, Receiver* r, Pixel& px) const {
    if (!(pos.w > 0.0f && light_.shadowed > 0.0f)) return false;
    if (!render::map_covers(light_, glm::vec3(pos))) {
      px.v = render::uncovered_visibility(light_, glm::vec3(pos), nw);
      return false;
    }
    ::new (r) Receiver(render::light_space_receiver(light_, glm::vec3(pos), nw, fw));  // in place, not copied
    return -r->p.z > 0.0;
  }

  // Whether run() classifies its receivers (and takes a z_start for it).
  bool classifies() const { return in_.method != ASSM_METHOD_PCSS; }
  KernelGroup kernel_group() const { return KernelGroup(sm_, shape_); }
  double kernel_start(const KernelGroup& group) const { return group.start(hsm_); }

  // penumbra_selection.comp's select_pixel, then the visibility, for a
  // pixel with receiver() true. For ADAPTIVE with section 5.2 (`est`
  // given) a penumbra pixel stops before the selection, with its estimate
  // in `est` and `s_scr` and px.pending set: finish() takes it on once
  // every pixel's s_scr is known. z_start: classify()'s.
  Pixel run(int x, int y, const glm::vec4& pos, const glm::vec3& nw, const glm::vec3& fw, const Receiver& r,
            double z_start, PenumbraEstimate* est, float* s_scr) const {
    Pixel px;
    if (!classifies()) {  // PCSS: no classification, every receiver runs
      px.debug = {2.0f, 0.0f, 0.0f, 1.0f};
      px.v = float(pcss_visibility(sm_, hsm_, shape_, r) * facet_visibility(shape_, r, params_.integral));
      px.computed = true;
      return px;
    }
    const SsmResult k = classify(sm_, hsm_, shape_, r, z_start);
    const double w = 2.0 * std::max(k.kernel_half.x, k.kernel_half.y);
    px.debug = {float(k.cls), 0.0f, float(w), 0.0f};
    if (k.cls != PixelClass::Penumbra) {
      px.v = k.cls == PixelClass::Umbra ? 0.0f : float(facet_visibility(shape_, r, params_.integral));
      return px;
    }
    if (!light_above_horizon(r) && !(std::abs(light_measure(r)) > 1e-12)) return px;  // below the horizon
    px.debug.w = 1.0f;
    if (in_.method == ASSM_METHOD_ADAPTIVE) {
      const AdaptiveResult level = adaptive_level(sm_, hsm_, shape_, r, k, tk_);
      px.debug.y = float(level.lambda);
      if (est) {
        *est = {k.kernel_half, level.lambda, k.level, {}};
        *s_scr = penumbra_size(pos, nw, r, k, level.z_occ, est->view);
        px.pending = true;
        return px;
      }
      return finish_adaptive(x, y, pos, nw, fw, &r, k, level.lambda, kInf, nullptr, px);
    }
    px.computed = true;
    const Integral integral = params_.integral;
    px.v = float(in_.method == ASSM_METHOD_GBP06
                     ? gbp06_visibility(sm_, shape_, r, integral, k)
                     : contour_visibility(sm_, shape_, r, k.kernel_half, params_.t, integral, nullptr, &hsm_, 0));
    return px;
  }

  // A pending pixel of run(): section 5.2's selection with `s_scr` (its own
  // or a smaller one near it), then its visibility. `px` holds run()'s debug.
  Pixel finish(int x, int y, const glm::vec4& pos, const glm::vec3& nw, const glm::vec3& fw,
               const PenumbraEstimate& est, float s_scr, Pixel px) const {
    SsmResult k;
    k.cls = PixelClass::Penumbra;
    k.kernel_half = est.kernel_half;
    k.level = est.level;
    return finish_adaptive(x, y, pos, nw, fw, nullptr, k, est.lambda, s_scr, &est.view, px);
  }

 private:
  static constexpr float kInf = std::numeric_limits<float>::infinity();

  // Section 5.2's selection and the visibility of a classified penumbra
  // pixel; its receiver `r` built here if null (a gap needs none), and its
  // camera terms `view` found here if null.
  Pixel finish_adaptive(int x, int y, const glm::vec4& pos, const glm::vec3& nw, const glm::vec3& fw,
                        const Receiver* r, const SsmResult& k, double lambda, float s_scr, const ViewTerms* view,
                        Pixel px) const {
    const SurfaceSelection sel = select(x, y, pos, nw, s_scr, view);
    px.lattice = sel.k;
    if (!sel.computed) {
      px.debug.w = 0.0f;
      px.weight = 0.0f;
      px.gap = true;
      return px;
    }
    if (sel.at != glm::vec3(pos) && sample_at(sel.at, nw, fw, px)) return px;
    px.computed = true;
    const Receiver own = r ? Receiver{} : render::light_space_receiver(light_, glm::vec3(pos), nw, fw);
    px.v = float(adaptive_blend(in_.map->levels, hsm_, shape_, r ? *r : own, k, lambda, params_));
    return px;
  }

  // ADAPTIVE's visibility at a lattice sample y, its cell's centre on the
  // tangent plane (core/surface_lattice.h), classified again there as it
  // may be lit or in the umbra. False where y is not in the map (the pixel
  // is then evaluated at its own receiver).
  bool sample_at(const glm::vec3& y, const glm::vec3& nw, const glm::vec3& fw, Pixel& px) const {
    if (!render::map_covers(light_, y)) return false;
    const Receiver ry = render::light_space_receiver(light_, y, nw, fw);
    if (!(-ry.p.z > 0.0)) return false;
    const SsmResult ky = classify(sm_, hsm_, shape_, ry);
    if (ky.cls != PixelClass::Penumbra) {
      px.v = ky.cls == PixelClass::Umbra ? 0.0f : float(facet_visibility(shape_, ry, params_.integral));
      return true;
    }
    if (!light_above_horizon(ry) && !(std::abs(light_measure(ry)) > 1e-12)) return true;  // v = 1
    const AdaptiveResult ly = adaptive_level(sm_, hsm_, shape_, ry, ky, tk_);
    px.debug.y = float(ly.lambda);
    px.computed = true;
    px.v = float(adaptive_blend(in_.map->levels, hsm_, shape_, ry, ky, ly.lambda, params_));
    return true;
  }

  // Whether the whole light is above r's horizon, so that its irradiance
  // measure is positive without computing it (most pixels; the area
  // measure is always the light's area).
  bool light_above_horizon(const Receiver& r) const {
    return params_.integral == Integral::Area || light_above(shape_, r.to_plane(r.p), r.plane_rot * r.n);
  }

  double light_measure(const Receiver& r) const {
    const LightPlaneMeasure m{params_.integral, r.to_plane(r.p), r.plane_rot * r.n};
    return shape_.round() ? round_light_measure(shape_.round_axes, m) : m(shape_.polygon);
  }

  // Eq. (4) and (5): the penumbra's screen size at a penumbra pixel, and
  // eq. (5)'s camera terms there into `view` (the selection reads them).
  float penumbra_size(const glm::vec4& pos, const glm::vec3& nw, const Receiver& r, const SsmResult& k,
                      double z_occ, ViewTerms& view) const {
    // Eq. (4) with the light's smaller width (an underestimate only adds
    // samples); without an occluder texel near p' the kernel's z_min.
    const double zp = -r.p.z, res = sm_.resolution, tan = sm_.tan_half;
    const double lw = 2.0 * std::min(light_.half_x, light_.half_y);
    const double kw = 2.0 * std::min(k.kernel_half.x, k.kernel_half.y);
    double s_obj = z_occ > 0.0 ? penumbra_object_size(lw, zp, z_occ) : kernel_penumbra_size(kw, zp, tan, int(res));
    // The sun's penumbra grows as tan * (z_p - z_occ); its map is orthographic.
    if (sm_.orthographic) s_obj = z_occ > 0.0 ? lw * (zp - z_occ) : kw * (2.0 * tan / res);
    view = view_terms(glm::vec3(pos), glm::normalize(nw), *in_.frame);
    return float(double(in_.frame->screen.x) * s_obj * double(view.n_dot_v / view.z_pe));
  }

  // Section 5.2's eq. (6) with `s_scr`, away from the discontinuity
  // buffer's marks (+inf: every pixel computed).
  SurfaceSelection select(int x, int y, const glm::vec4& pos, const glm::vec3& nw, float s_scr,
                          const ViewTerms* view) const {
    SurfaceSelection all;
    all.at = glm::vec3(pos);
    const float s_min = light_.s_min;
    if (!(s_min > 0.0f) || !in_.discontinuity || !(s_scr < kInf)) return all;
    if ((*in_.discontinuity)[size_t(y) * size_t(in_.frame->size.x) + size_t(x)]) return all;
    if (near_another_map(x, y, int(light_.pattern_size))) return all;
    const glm::vec3 x_pos(pos), n = glm::normalize(nw);
    return select_on_surface(s_scr, s_min, int(light_.pattern_size), x_pos, n, *in_.frame, x, y,
                             view ? *view : view_terms(x_pos, n, *in_.frame));
  }

  // penumbra_selection.comp's near_another_map.
  bool near_another_map(int x, int y, int h) const {
    if (!render::map_shares_receivers(light_)) return false;
    for (int k = 0; k < 4; ++k) {
      const int qx = std::clamp(x + ((k & 1) ? h : -h), 0, g_.width - 1);
      const int qy = std::clamp(y + ((k & 2) ? h : -h), 0, g_.height - 1);
      const glm::vec4 p = g_.position[size_t(qy) * size_t(g_.width) + size_t(qx)];
      if (p.w > 0.0f && !render::map_owns(light_, glm::vec3(p))) return true;
    }
    return false;
  }

  const SoftInputs& in_;
  const GBuffer& g_;
  const gpu::LightParams& light_;
  const ShadowMapData& sm_;
  const Hsm& hsm_;
  LightShape shape_;
  double tk_ = 1e30;
  AdaptiveParams params_;
};

}  // namespace

SoftCounts soft_visibility(const GBuffer& g, const SoftInputs& in, VBuffer& out, const TileRunner& run,
                           const FrameToken& token) {
  const SoftPixel pixel(in, g);
  std::atomic<uint64_t> computed{0}, gaps{0};
  const bool debug = !out.debug.empty();
  // Section 5.2 in two steps: every pixel classified and its s_scr
  // estimated, then the penumbra pixels selected with the smallest s_scr
  // around them (window_minimum) and computed.
  const bool two_steps = in.method == ASSM_METHOD_ADAPTIVE && in.discontinuity && in.light->s_min > 0.0f;
  if (two_steps) {
    reserve_large(out.estimate, g.pixels());
    reserve_large(out.pending, g.pixels());
    reserve_large(out.s_window, g.pixels());
    reserve_large(out.s_rows, g.pixels());
    out.estimate.resize(g.pixels());  // read only where pending
    out.pending.resize(g.pixels());
    out.s_window.resize(g.pixels());  // the pixels' own s_scr first, then the window's
  }
  const auto store = [&](size_t i, const Pixel& p, uint64_t& c, uint64_t& gp) {
    if (!p.gap) out.v[i] = p.v;
    out.weight[i] = p.weight;
    out.lattice[i] = int16_t(p.lattice);
    if (debug) out.debug[i] = p.debug;
    c += p.computed;
    gp += p.gap;
  };
  // f(x0, x1, y, computed, gaps) on each run [x0, x1) of up to kRun pixels
  // of a tile's rows, inlined in the tile loop. f checks `token` between
  // pixels too: a wide kernel takes milliseconds, and a cancel stops within
  // the tile (for_each_tile then throws; the tile is discarded).
  const auto each_run = [&](const auto& f) {
    run.for_each_tile(
        g.width, g.height,
        [&](int x0, int y0, int x1, int y1) {
          uint64_t c = 0, gp = 0;
          for (int y = y0; y < y1; ++y)
            for (int x = x0; x < x1; x += kRun) {
              if (token.cancelled()) return;
              f(x, std::min(x + kRun, x1), y, c, gp);
            }
          computed += c;
          gaps += gp;
        },
        token);
  };
  const auto index = [&](int x, int y) { return size_t(y) * size_t(g.width) + size_t(x); };
  // Section 3's refinement is started once for each run (KernelGroup), not
  // where the debug output shows each kernel's own last refinement.
  const bool grouped = pixel.classifies() && !debug;
  each_run([&](int x0, int x1, int y, uint64_t& c, uint64_t& gp) {
    // Receivers constructed by pixel.receiver(), left uninitialised before:
    // Receiver is trivially destructible.
    union Slot {
      Slot() {}
      Receiver r;
    };
    static_assert(std::is_trivially_destructible_v<Receiver>);
    std::array<Slot, kRun> receivers;
    std::array<bool, kRun> runs{};
    KernelGroup group = pixel.kernel_group();
    for (int x = x0; x < x1; ++x) {
      const size_t i = index(x, y);
      const glm::vec4 pos = g.position[i];
      if (two_steps) {
        out.pending[i] = 0u;
        out.s_window[i] = std::numeric_limits<float>::infinity();
      }
      if (pos.w > 0.0f && !render::map_owns(*in.light, glm::vec3(pos))) continue;  // another face's
      Pixel p;
      Receiver* r = &receivers[size_t(x - x0)].r;
      runs[size_t(x - x0)] = pixel.receiver(pos, glm::vec3(g.normal[i]), glm::vec3(g.facet[i]), r, p);
      if (!runs[size_t(x - x0)]) store(i, p, c, gp);
      else if (grouped) group.add(*r);
    }
    const double z_start = grouped ? pixel.kernel_start(group) : -std::numeric_limits<double>::infinity();
    for (int x = x0; x < x1; ++x) {
      if (!runs[size_t(x - x0)]) continue;
      if (token.cancelled()) return;
      const size_t i = index(x, y);
      const Pixel p = pixel.run(x, y, g.position[i], glm::vec3(g.normal[i]), glm::vec3(g.facet[i]),
                                receivers[size_t(x - x0)].r, z_start, two_steps ? &out.estimate[i] : nullptr,
                                two_steps ? &out.s_window[i] : nullptr);
      if (p.pending) {
        out.pending[i] = 1u;
        if (debug) out.debug[i] = p.debug;
        continue;
      }
      store(i, p, c, gp);
    }
  });
  if (!two_steps) return {computed.load(), gaps.load()};
  const auto rows = [&](int n, const std::function<void(int, int)>& f) { run.for_each(n, f, token); };
  window_minimum(out.s_window, g.width, g.height, penumbra_window_radius(int(in.light->pattern_size)), out.s_rows,
                 out.s_window, rows);
  each_run([&](int x0, int x1, int y, uint64_t& c, uint64_t& gp) {
    for (int x = x0; x < x1; ++x) {
      const size_t i = index(x, y);
      if (!out.pending[i]) continue;
      if (token.cancelled()) return;
      Pixel start;
      if (debug) start.debug = out.debug[i];
      store(i,
            pixel.finish(x, y, g.position[i], glm::vec3(g.normal[i]), glm::vec3(g.facet[i]), out.estimate[i],
                         out.s_window[i], start),
            c, gp);
    }
  });
  return {computed.load(), gaps.load()};
}

}  // namespace assm::cpu
