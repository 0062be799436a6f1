#include "core/screen_selection.h"

#include "shaders/gpu_types.h"

#include <algorithm>
#include <cmath>

namespace assm {

double penumbra_object_size(double light_width, double z_p, double z_occ) {
  return light_width * (z_p - z_occ) / z_occ;
}

double kernel_penumbra_size(double kernel_width, double z_p, double tan_half, int resolution) {
  return kernel_width * z_p * 2.0 * tan_half / resolution;
}

double penumbra_screen_size(double s_obj, double eta, double z_pe, double n_dot_v) {
  return eta * s_obj * n_dot_v / z_pe;
}

void window_minimum(const std::vector<float>& in, int w, int h, int radius, std::vector<float>& tmp,
                    std::vector<float>& out, const RowBands& rows) {
  const auto bands = [&](const std::function<void(int, int)>& f) {
    if (rows) rows(h, f);
    else f(0, h);
  };
  tmp.resize(in.size());
  out.resize(in.size());
  // Separable: along the rows, then down the columns (min is exact, so the
  // result is the square's minimum whatever the order).
  bands([&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* a = in.data() + size_t(y) * size_t(w);
      float* t = tmp.data() + size_t(y) * size_t(w);
      std::copy_n(a, size_t(w), t);
      for (int d = -radius; d <= radius; ++d) {
        const int x0 = std::max(0, -d), x1 = std::min(w, w - d);  // x + d inside the row
        for (int x = x0; x < x1; ++x) t[x] = std::min(t[x], a[x + d]);
      }
    }
  });
  bands([&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      float* o = out.data() + size_t(y) * size_t(w);
      std::copy_n(tmp.data() + size_t(y) * size_t(w), size_t(w), o);
      for (int q = std::max(0, y - radius); q <= std::min(h - 1, y + radius); ++q) {
        const float* t = tmp.data() + size_t(q) * size_t(w);
        for (int x = 0; x < w; ++x) o[x] = std::min(o[x], t[x]);
      }
    }
  });
}

std::vector<uint8_t> discontinuity_mask(const std::vector<float>& depth, const std::vector<float>& normal,
                                        int w, int h, int radius, const RowBands& rows) {
  DiscontinuityBuffers b;
  discontinuity_mask(depth, normal, w, h, radius, b, rows);
  return std::move(b.mask);
}

void discontinuity_mask(const std::vector<float>& depth, const std::vector<float>& normal, int w, int h, int radius,
                        DiscontinuityBuffers& b, const RowBands& rows) {
  const auto bands = [&](const std::function<void(int, int)>& f) {
    if (rows) rows(h, f);
    else f(0, h);
  };
  const auto at = [&](int x, int y) { return size_t(std::clamp(y, 0, h - 1)) * size_t(w) + size_t(std::clamp(x, 0, w - 1)); };
  std::vector<uint8_t>& edge = b.edge;
  edge.resize(size_t(w) * size_t(h));
  // The pixel's edge flag from its 3x3 neighbours k(dx, dy) (clamped at
  // the border): Sobel's d/dx, (1 2 1) down the columns x + 1 and x - 1,
  // and d/dy, its transpose, of the depth and the normal's three channels
  // (the taps of weight 0 left out); the same sums in the same order
  // wherever it is.
  const auto sobel = [&](size_t c, const auto& k) {
    const bool covered = depth[c] > 0.0f;
    bool mixed = false;
    size_t q[3][3];  // q[dy + 1][dx + 1]
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        q[dy + 1][dx + 1] = k(dx, dy);
        mixed |= (depth[q[dy + 1][dx + 1]] > 0.0f) != covered;
      }
    if (!covered || mixed) return mixed;
    const auto gradient = [&](const auto& v) {
      const double gx = (double(v(q[0][2])) - double(v(q[0][0]))) + 2.0 * (double(v(q[1][2])) - double(v(q[1][0]))) +
                        (double(v(q[2][2])) - double(v(q[2][0])));
      const double gy = (double(v(q[2][0])) - double(v(q[0][0]))) + 2.0 * (double(v(q[2][1])) - double(v(q[0][1]))) +
                        (double(v(q[2][2])) - double(v(q[0][2])));
      return gx * gx + gy * gy;
    };
    const double dz = std::sqrt(gradient([&](size_t i) { return depth[i]; })) / 8.0;
    double dn2 = 0.0;
    for (size_t ch = 0; ch < 3; ++ch) dn2 += gradient([&](size_t i) { return normal[3 * i + ch]; });
    return dz > ASSM_SOBEL_DEPTH * depth[c] || std::sqrt(dn2) / 8.0 > ASSM_SOBEL_NORMAL;
  };
  bands([&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const bool inner_row = y > 0 && y < h - 1;
      for (int x = 0; x < w; ++x) {
        const size_t c = size_t(y) * size_t(w) + size_t(x);
        if (inner_row && x > 0 && x < w - 1) {
          const ptrdiff_t row = ptrdiff_t(w);
          edge[c] = sobel(c, [&](int dx, int dy) { return size_t(ptrdiff_t(c) + dy * row + dx); });
        } else {
          edge[c] = sobel(c, [&](int dx, int dy) { return at(x + dx, y + dy); });
        }
      }
    }
  });
  // Widen: separable max over a square of half width `radius`, as ORs of
  // whole shifted rows (which the compiler vectorises).
  std::vector<uint8_t>&tmp = b.tmp, &out = b.mask;
  tmp.resize(edge.size());
  out.resize(edge.size());
  bands([&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      uint8_t* t = tmp.data() + size_t(y) * size_t(w);
      const uint8_t* e = edge.data() + size_t(y) * size_t(w);
      std::fill(t, t + w, uint8_t(0));
      for (int d = -radius; d <= radius; ++d) {
        const int x0 = std::max(0, -d), x1 = std::min(w, w - d);  // x + d inside the row
        for (int x = x0; x < x1; ++x) t[x] |= e[x + d];
      }
    }
  });
  bands([&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      uint8_t* o = out.data() + size_t(y) * size_t(w);
      std::fill(o, o + w, uint8_t(0));
      for (int yy = std::max(0, y - radius); yy <= std::min(h - 1, y + radius); ++yy) {
        const uint8_t* t = tmp.data() + size_t(yy) * size_t(w);
        for (int x = 0; x < w; ++x) o[x] |= t[x];
      }
    }
  });
}

}  // namespace assm
