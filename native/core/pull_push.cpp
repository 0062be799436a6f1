#include "core/pull_push.h"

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

struct Level {
  int w = 0, h = 0;
  std::vector<float> v, wt;
  size_t at(int x, int y) const { return size_t(y) * size_t(w) + size_t(x); }
};

}  // namespace

std::vector<float> pull_push(const std::vector<float>& value, const std::vector<float>& weight, int width,
                             int height) {
  std::vector<Level> levels(1);
  levels[0] = {width, height, value, weight};
  while (levels.back().w > 1 || levels.back().h > 1) {
    const Level& f = levels.back();
    Level c{(f.w + 1) / 2, (f.h + 1) / 2, {}, {}};
    c.v.assign(size_t(c.w) * size_t(c.h), 0.0f);
    c.wt.assign(c.v.size(), 0.0f);
    for (int y = 0; y < c.h; ++y)
      for (int x = 0; x < c.w; ++x) {
        float sw = 0.0f, sv = 0.0f;
        for (int k = 0; k < 16; ++k) {
          const int dx = (k & 3) - 1, dy = (k >> 2) - 1;
          const int fx = 2 * x + dx, fy = 2 * y + dy;
          if (fx < 0 || fy < 0 || fx >= f.w || fy >= f.h) continue;
          const float h = kTent[dx + 1] * kTent[dy + 1] * f.wt[f.at(fx, fy)];
          sw += h;
          sv += h * f.v[f.at(fx, fy)];
        }
        c.v[c.at(x, y)] = sw > 0.0f ? sv / sw : 0.0f;
        c.wt[c.at(x, y)] = std::min(sw, 1.0f);
      }
    levels.push_back(std::move(c));
  }
  for (size_t l = levels.size() - 1; l-- > 0;) {
    Level& f = levels[l];
    const Level& c = levels[l + 1];
    for (int y = 0; y < f.h; ++y)
      for (int x = 0; x < f.w; ++x) {
        const float cx = (float(x) + 0.5f) * 0.5f - 0.5f, cy = (float(y) + 0.5f) * 0.5f - 0.5f;
        const int x0 = int(std::floor(cx)), y0 = int(std::floor(cy));
        const float fx = cx - float(x0), fy = cy - float(y0);
        const auto cv = [&](int xx, int yy) { return c.v[c.at(std::clamp(xx, 0, c.w - 1), std::clamp(yy, 0, c.h - 1))]; };
        const float up = (1 - fy) * ((1 - fx) * cv(x0, y0) + fx * cv(x0 + 1, y0)) +
                         fy * ((1 - fx) * cv(x0, y0 + 1) + fx * cv(x0 + 1, y0 + 1));
        const size_t i = f.at(x, y);
        f.v[i] = f.wt[i] * f.v[i] + (1.0f - f.wt[i]) * up;
      }
  }
  return levels[0].v;
}

}  // namespace assm
