#include "core/pull_push.h"

#include <algorithm>
#include <cmath>

namespace assm {
namespace {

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
        for (int k = 0; k < 4; ++k) {
          const int fx = 2 * x + (k & 1), fy = 2 * y + (k >> 1);
          if (fx >= f.w || fy >= f.h) continue;
          sw += f.wt[f.at(fx, fy)];
          sv += f.wt[f.at(fx, fy)] * f.v[f.at(fx, fy)];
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
