#include "core/surface_lattice.h"

#include <glm/common.hpp>
#include <glm/exponential.hpp>
#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cmath>
#include <numbers>

namespace assm {
namespace {

// floor(x) as an int, equal to int(std::floor(x)) wherever that fits
// (|x| <= 1e9); beyond, and for NaN, a value as far out, which every
// caller's range or cell test then rejects. On x86-64's baseline (no
// SSE4.1 rounding) std::floor on a float is a longer sequence, a third of
// lattice_value's samples in a profile; and converting an out-of-range
// float to int is undefined.
int floor_int(float x) {
  if (!(x >= -1e9f)) return -1000000000;
  if (!(x <= 1e9f)) return 1000000000;
  const int i = int(x);  // toward zero: one less below zero unless whole
  return i - int(float(i) > x);
}
glm::ivec2 floor_int(const glm::vec2& v) { return {floor_int(v.x), floor_int(v.y)}; }

// 2^e exactly, as std::ldexp(1.0f, e) (a libm call per use, and the
// selection's lattice takes several per pixel): the exponent field set
// where 2^e is a normal float.
float power_of_two(int e) {
  if (e < -126 || e > 127) return std::ldexp(1.0f, e);
  return std::bit_cast<float>(std::uint32_t(e + 127) << 23);
}

// 2^(k / 2) for an integer k, as std::exp2(0.5f * k): 2^floor(k / 2)
// times sqrt(2) rounded where k is odd. That is exp2's float too: its
// error is within 0.502 ulp, and 2^(m + 1/2) lies 0.2 ulp from
// float(sqrt(2)) 2^m, far from any midpoint.
float half_power_of_two(int k) {
  return (k & 1 ? std::numbers::sqrt2_v<float> : 1.0f) * power_of_two(k >> 1);
}

}  // namespace

SurfaceLattice::SurfaceLattice(int code, const glm::vec3& n) : k(code) {
  if (dense()) return;
  checker = (k & 1) != 0;
  cell = power_of_two(k >> 1);  // 2^floor(k / 2), exactly
  const glm::vec3 m = glm::abs(n);
  a = m.x >= m.y && m.x >= m.z ? 0 : m.y >= m.z ? 1 : 2;
  u = (a + 1) % 3;
  v = (a + 2) % 3;
}

// (Over a power of two: the product by its inverse is the same float.)
glm::ivec2 SurfaceLattice::cell_of(const glm::vec3& x) const { return floor_int(coords(x) * (1.0f / cell)); }

glm::vec3 SurfaceLattice::centre_on_plane(glm::ivec2 c, const glm::vec3& x, const glm::vec3& n) const {
  const glm::vec2 uv = coords(x);
  const glm::vec2 centre = (glm::vec2(c) + 0.5f) * cell;
  glm::vec3 y = x;
  y[u] = centre.x;
  y[v] = centre.y;
  y[a] = x[a] - (n[u] * (centre.x - uv.x) + n[v] * (centre.y - uv.y)) / n[a];
  return y;
}

SurfaceLattice::Surrounding SurfaceLattice::surrounding(const glm::vec3& x) const {
  // The lattice's coordinates at x: cell indices on the square lattice,
  // (c.x + c.y, c.x - c.y) / 2 on the checkerboard's, whose samples then
  // lie on the integers.
  const glm::vec2 p = coords(x) * (1.0f / cell) - 0.5f;
  const glm::vec2 q = checker ? glm::vec2(p.x + p.y, p.x - p.y) * 0.5f : p;
  const glm::vec2 q0(floor_int(q)), f = q - q0;
  Surrounding s;
  for (int i = 0; i < 4; ++i) {
    const glm::ivec2 d(i & 1, i >> 1);
    const glm::ivec2 e = glm::ivec2(q0) + d;
    s.cell[i] = checker ? glm::ivec2(e.x + e.y, e.x - e.y) : e;
    s.weight[i] = (d.x ? f.x : 1.0f - f.x) * (d.y ? f.y : 1.0f - f.y);
  }
  return s;
}

ViewTerms view_terms(const glm::vec3& x, const glm::vec3& n, const gpu::FrameParams& frame) {
  const bool perspective = frame.camera_pos.w > 0.0f;
  const glm::vec3 to_eye = perspective ? glm::normalize(glm::vec3(frame.camera_pos) - x) : -glm::vec3(frame.camera_dir);
  return {perspective ? -(frame.view * glm::vec4(x, 1.0f)).z : 1.0f, std::abs(glm::dot(n, to_eye))};
}

SurfaceLattice surface_lattice(float s_scr, float s_min, int h, const glm::vec3& n, const gpu::FrameParams& frame,
                               const ViewTerms& view) {
  const float s = s_scr / s_min;
  if (!(s > 1.0f)) return {};
  const float z_pe = view.z_pe, n_dot_v = view.n_dot_v;
  const float pixel = z_pe / frame.screen.x;  // a pixel's width at x, facing the camera
  // s pixels across the penumbra's narrowest screen direction, where the
  // surface is foreshortened by |n . v|: s pixel / |n . v| = s_obj / s_min
  // on the surface, whatever the view; at most h pixels in the widest.
  const float facing = std::max(n_dot_v, 1e-6f), sqrt2 = std::numbers::sqrt2_v<float>;
  const float spacing = std::min(s * pixel / facing, float(h) * pixel);
  int k = int(std::ceil(2.0f * std::log2(spacing)));
  // Every cell must own the pixel its centre lands in, so that its sample
  // exists: it spans sqrt(2) pixels or more across the foreshortened
  // direction too (a checkerboard's cells are its spacing / sqrt(2)).
  const int within_h = k;
  while (power_of_two(k >> 1) * facing < sqrt2 * pixel) ++k;
  // Seen so obliquely that such cells would leave more than the pattern
  // width h between samples (sqrt(2) h, the rounding up of figure 9's
  // values), the lattice stays within h: its cells' samples exist where
  // their centres' pixels lie in them, and the pull-push fills around the
  // others, as the paper's screen pattern does everywhere.
  if (half_power_of_two(k) > sqrt2 * float(h) * pixel) k = within_h;
  return SurfaceLattice(k, n);
}

bool pixel_of(const glm::vec3& y, const gpu::FrameParams& frame, glm::ivec2& px) {
  const glm::vec4 clip = frame.view_proj * glm::vec4(y, 1.0f);
  if (!(clip.w > 0.0f)) return false;
  px = floor_int((glm::vec2(clip) / clip.w * 0.5f + 0.5f) * glm::vec2(frame.size));
  return true;
}

bool in_image(glm::ivec2 px, const gpu::FrameParams& frame) {
  return px.x >= 0 && px.y >= 0 && px.x < int(frame.size.x) && px.y < int(frame.size.y);
}

SurfaceSelection select_on_surface(float s_scr, float s_min, int h, const glm::vec3& x, const glm::vec3& n,
                                   const gpu::FrameParams& frame, int i, int j, const ViewTerms& view) {
  SurfaceSelection sel;
  sel.at = x;
  const SurfaceLattice l = surface_lattice(s_scr, s_min, h, n, frame, view);
  if (l.dense()) return sel;
  // A receiver whose surrounding samples lie beyond the image's border is
  // computed: the reconstruction would miss them. They lie within two
  // spacings, at most sqrt(2) h pixels each (k rounds up).
  glm::ivec2 px;
  const int w = int(frame.size.x), ht = int(frame.size.y), margin = 3 * h;
  if (i < margin || j < margin || i >= w - margin || j >= ht - margin) {
    const SurfaceLattice::Surrounding around = l.surrounding(x);
    for (const glm::ivec2& c : around.cell)
      if (!pixel_of(l.centre_on_plane(c, x, n), frame, px) || !in_image(px, frame))
        return sel;
  }
  sel.k = l.k;
  const glm::ivec2 c = l.cell_of(x);
  sel.computed = false;
  if (!l.holds_sample(c)) return sel;
  const glm::vec3 y = l.centre_on_plane(c, x, n);
  if (!pixel_of(y, frame, px) || px != glm::ivec2(i, j)) return sel;
  sel.computed = true;
  sel.at = y;
  return sel;
}

LatticeStencil lattice_stencil(const LatticeImage& im, int k, int i, int j) {
  const int w = int(im.frame->size.x);
  const size_t here = size_t(j) * size_t(w) + size_t(i);
  const glm::vec3 x((*im.position)[here]);
  const glm::vec3 n((*im.normal)[here]);  // its length does not matter here
  const SurfaceLattice l(k, n);
  const SurfaceLattice::Surrounding around = l.surrounding(x);
  LatticeStencil st;
  st.k = std::int16_t(k);
  // A point of the tangent plane moved by (du, dv) across the dominant
  // axis is clip(x) + du cu + dv cv in clip space: the projection is
  // linear in homogeneous coordinates.
  const glm::mat4& m = im.frame->view_proj;
  const glm::vec4 cx = m * glm::vec4(x, 1.0f);
  const float inv_na = 1.0f / n[l.a];
  const glm::vec4 cu = m[l.u] - (n[l.u] * inv_na) * m[l.a], cv = m[l.v] - (n[l.v] * inv_na) * m[l.a];
  const glm::vec2 uv = l.coords(x), size(im.frame->size);
  const float inv_cell = 1.0f / l.cell, n2 = glm::dot(n, n);
  // The four samples' chains (projection, pixel, loads, tests) do not
  // depend on each other: they run side by side, each test's outcome
  // gathered into `ok` rather than returned at once, so that they overlap
  // (the surface reconstruction's time is these chains; the arithmetic is
  // unchanged).
  glm::vec2 d[4];
  glm::ivec2 px[4];
  bool ok = true;
  for (int s = 0; s < 4; ++s) {
    d[s] = (glm::vec2(around.cell[s]) + 0.5f) * l.cell - uv;
    const glm::vec4 clip = cx + d[s].x * cu + d[s].y * cv;
    ok &= clip.w > 0.0f;
    px[s] = floor_int((glm::vec2(clip) / clip.w * 0.5f + 0.5f) * size);
    ok &= in_image(px[s], *im.frame);
  }
  if (!ok) return st;
  for (int s = 0; s < 4; ++s) {
    const glm::ivec2 c = around.cell[s];
    const size_t o = size_t(px[s].y) * size_t(w) + size_t(px[s].x);
    // The pixel must show this cell of the same surface: not an occluder
    // in front of it, nor a receiver across an edge.
    const glm::vec4 xo = (*im.position)[o];
    const glm::vec3 no((*im.normal)[o]);
    const float ya = x[l.a] - (n[l.u] * d[s].x + n[l.v] * d[s].y) * inv_na;
    const float cos_no = glm::dot(no, n);  // > |no| |n| / 2: within 60 degrees
    ok &= (xo.w > 0.0f) & (floor_int(l.coords(glm::vec3(xo)) * inv_cell) == c) &
          (std::abs(xo[l.a] - ya) <= l.cell) & (cos_no > 0.0f) & (4.0f * cos_no * cos_no > glm::dot(no, no) * n2);
    st.sample[s] = std::uint32_t(o);
    st.weight[s] = around.weight[s];
  }
  if (!ok) return LatticeStencil{std::int16_t(k)};
  st.found = true;
  return st;
}

bool stencil_value(const LatticeStencil& st, const std::vector<float>& v, const std::vector<float>& weight,
                   float& value) {
  if (!st.found) return false;
  float sum = 0.0f;
  for (int s = 0; s < 4; ++s) {
    const size_t o = st.sample[s];
    if (!(weight[o] >= 1.0f)) return false;
    sum += st.weight[s] * v[o];
  }
  value = sum;
  return true;
}

bool lattice_value(const LatticeImage& im, int k, int i, int j, float& value) {
  return stencil_value(lattice_stencil(im, k, i, j), *im.v, *im.weight, value);
}

}  // namespace assm
