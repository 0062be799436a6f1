#include "core/pull_push.h"

#include <glm/vec4.hpp>

#include <algorithm>
#include <cmath>

namespace assm {
namespace {

// The pull's tent over the fine texels 2i - 1 .. 2i + 2 of coarse texel i:
// the transpose of the push's bilinear up-sampling. A box over 2i, 2i + 1
// moves a lone sample half a fine texel to the coarse texel's centre, so
// the reconstruction would depend on where the samples fall on the 2x2
// grid; the tent reconstructs a linear ramp exactly wherever they fall.
constexpr float kTent[4] = {0.25f, 0.75f, 0.75f, 0.25f};

}  // namespace

glm::ivec2 pull_push_origin(const glm::mat4& view_proj, int width, int height) {
  const glm::vec4 clip = view_proj * glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
  if (!(clip.w > 0.0f)) return glm::ivec2(0);
  constexpr double period = double(1 << ASSM_PULL_PUSH_ANCHOR_LEVELS);
  const auto wrap = [&](double ndc, int size) {
    const double px = std::floor((0.5 * ndc + 0.5) * size);
    if (!std::isfinite(px)) return 0;
    const double m = std::fmod(-px, period);
    return int(m < 0.0 ? m + period : m);
  };
  return {wrap(double(clip.x) / double(clip.w), width), wrap(double(clip.y) / double(clip.w), height)};
}

void PullPush::pull_rows(size_t l, int y0, int y1) {
  const Level& f = levels_[l - 1];
  Level& c = levels_[l];
  // Coarse texel x reads fine columns 2x - 1 - o.x .. 2x + 2 - o.x: those
  // of [x_lo, x_hi) all lie inside the fine level, and there the taps need
  // no bounds test (the same taps, summed in the same order).
  const int x_lo = std::min((f.o.x + 2) / 2, c.w);
  int x_hi = x_lo;
  while (x_hi < c.w && 2 * x_hi + 2 - f.o.x < f.w) ++x_hi;
  const auto store = [&](int x, int y, float sw, float sv) {
    const size_t o = size_t(y) * size_t(c.w) + size_t(x);
    c.v[o] = sw > 0.0f ? sv / sw : 0.0f;
    c.wt[o] = std::min(sw, 1.0f);
  };
  const auto edge = [&](int x, int y) {
    float sw = 0.0f, sv = 0.0f;
    for (int k = 0; k < 16; ++k) {
      const int dx = (k & 3) - 1, dy = (k >> 2) - 1;
      const int fx = 2 * x + dx - f.o.x, fy = 2 * y + dy - f.o.y;
      if (fx < 0 || fy < 0 || fx >= f.w || fy >= f.h) continue;
      const size_t i = size_t(fy) * size_t(f.w) + size_t(fx);
      const float h = kTent[dx + 1] * kTent[dy + 1] * f.wt[i];
      sw += h;
      sv += h * f.v[i];
    }
    store(x, y, sw, sv);
  };
  for (int y = y0; y < y1; ++y) {
    const int fy0 = 2 * y - 1 - f.o.y;
    if (fy0 < 0 || fy0 + 3 >= f.h) {
      for (int x = 0; x < c.w; ++x) edge(x, y);
      continue;
    }
    for (int x = 0; x < x_lo; ++x) edge(x, y);
    const float* wt = f.wt.data() + size_t(fy0) * size_t(f.w);
    const float* v = f.v.data() + size_t(fy0) * size_t(f.w);
    for (int x = x_lo; x < x_hi; ++x) {
      const size_t fx0 = size_t(2 * x - 1 - f.o.x);
      float sw = 0.0f, sv = 0.0f;
      for (int dy = 0; dy < 4; ++dy)
        for (int dx = 0; dx < 4; ++dx) {
          const size_t i = size_t(dy) * size_t(f.w) + fx0 + size_t(dx);
          const float h = kTent[dx] * kTent[dy] * wt[i];
          sw += h;
          sv += h * v[i];
        }
      store(x, y, sw, sv);
    }
    for (int x = x_hi; x < c.w; ++x) edge(x, y);
  }
}

void PullPush::push_rows(size_t l, int y0, int y1) {
  Level& f = levels_[l];
  const Level& c = levels_[l + 1];
  const auto cv = [&](int x, int y) {
    return c.v[size_t(std::clamp(y, 0, c.h - 1)) * size_t(c.w) + size_t(std::clamp(x, 0, c.w - 1))];
  };
  for (int y = y0; y < y1; ++y)
    for (int x = 0; x < f.w; ++x) {
      const size_t i = size_t(y) * size_t(f.w) + size_t(x);
      if (f.wt[i] >= 1.0f) continue;  // a sample keeps its value
      const float cx = (float(x + f.o.x) + 0.5f) * 0.5f - 0.5f, cy = (float(y + f.o.y) + 0.5f) * 0.5f - 0.5f;
      const int x0 = int(std::floor(cx)), yy = int(std::floor(cy));
      const float fx = cx - float(x0), fy = cy - float(yy);
      const float up = (1 - fy) * ((1 - fx) * cv(x0, yy) + fx * cv(x0 + 1, yy)) +
                       fy * ((1 - fx) * cv(x0, yy + 1) + fx * cv(x0 + 1, yy + 1));
      f.v[i] = f.wt[i] * f.v[i] + (1.0f - f.wt[i]) * up;
    }
}

void PullPush::run(std::vector<float>& value, const std::vector<float>& weight, int width, int height,
                   glm::ivec2 origin, const RowRunner& rows) {
  // Level 0's grid is the image behind `origin` empty columns and rows;
  // the coarser levels store their whole grid.
  size_t n = 1;
  for (int w = width + origin.x, h = height + origin.y; w > 1 || h > 1; w = (w + 1) / 2, h = (h + 1) / 2) ++n;
  levels_.resize(n);
  // Level 0 is the caller's buffer, swapped in and back out.
  levels_[0].w = width;
  levels_[0].h = height;
  levels_[0].o = origin;
  levels_[0].v.swap(value);
  levels_[0].wt = weight;
  for (size_t l = 1; l < n; ++l) {
    Level& c = levels_[l];
    const Level& f = levels_[l - 1];
    c.w = (f.o.x + f.w + 1) / 2;
    c.h = (f.o.y + f.h + 1) / 2;
    c.v.resize(size_t(c.w) * size_t(c.h));
    c.wt.resize(c.v.size());
    rows(c.h, [&](int y0, int y1) { pull_rows(l, y0, y1); });
  }
  for (size_t l = n - 1; l-- > 0;) rows(levels_[l].h, [&](int y0, int y1) { push_rows(l, y0, y1); });
  levels_[0].v.swap(value);
}

std::vector<float> pull_push(const std::vector<float>& value, const std::vector<float>& weight, int width,
                             int height, glm::ivec2 origin) {
  std::vector<float> v = value;
  PullPush().run(v, weight, width, height, origin, [](int rows, const std::function<void(int, int)>& f) { f(0, rows); });
  return v;
}

}  // namespace assm
