// Section 5.2's sparse pixels on the surface and their reconstruction
// there; CPU reference and the reasons: native/core/surface_lattice.h (keep
// the two in step). Needs `frame` (common.glsl).

struct SurfaceLattice {
  int k;         // ASSM_NO_LATTICE: none (every pixel computed)
  float cell;    // the cells' width in world units
  bool checker;  // only the cells of even parity hold samples
  int a, u, v;   // the normal's dominant axis and the two across it
};

SurfaceLattice lattice_of(int k, vec3 n) {
  SurfaceLattice l;
  l.k = k;
  l.checker = (k & 1) != 0;
  l.cell = exp2(float(k >> 1));  // 2^floor(k / 2), exactly
  vec3 m = abs(n);
  l.a = m.x >= m.y && m.x >= m.z ? 0 : m.y >= m.z ? 1 : 2;
  l.u = (l.a + 1) % 3;
  l.v = (l.a + 2) % 3;
  return l;
}

vec2 lattice_coords(SurfaceLattice l, vec3 x) { return vec2(x[l.u], x[l.v]); }
ivec2 lattice_cell_of(SurfaceLattice l, vec3 x) { return ivec2(floor(lattice_coords(l, x) / l.cell)); }
bool lattice_holds_sample(SurfaceLattice l, ivec2 c) { return !l.checker || ((c.x + c.y) & 1) == 0; }

// Cell c's centre on the tangent plane of the receiver (x, n).
vec3 lattice_centre_on_plane(SurfaceLattice l, ivec2 c, vec3 x, vec3 n) {
  vec2 uv = lattice_coords(l, x);
  vec2 centre = (vec2(c) + 0.5) * l.cell;
  vec3 y = x;
  y[l.u] = centre.x;
  y[l.v] = centre.y;
  y[l.a] = x[l.a] - (n[l.u] * (centre.x - uv.x) + n[l.v] * (centre.y - uv.y)) / n[l.a];
  return y;
}

// The four samples around x and their bilinear weights, in the lattice's
// coordinates (rotated by 45 degrees on the checkerboard).
void lattice_surrounding(SurfaceLattice l, vec3 x, out ivec2 cells[4], out float weights[4]) {
  vec2 p = lattice_coords(l, x) / l.cell - 0.5;
  vec2 q = l.checker ? vec2(p.x + p.y, p.x - p.y) * 0.5 : p;
  vec2 q0 = floor(q), f = q - q0;
  for (int i = 0; i < 4; ++i) {
    ivec2 d = ivec2(i & 1, i >> 1);
    ivec2 e = ivec2(q0) + d;
    cells[i] = l.checker ? ivec2(e.x + e.y, e.x - e.y) : e;
    weights[i] = (d.x != 0 ? f.x : 1.0 - f.x) * (d.y != 0 ? f.y : 1.0 - f.y);
  }
}

// The lattice for eq. (6)'s s_scr at receiver (x, n) (k ASSM_NO_LATTICE
// where every pixel is computed).
SurfaceLattice surface_lattice(float s_scr, float s_min, int h, vec3 x, vec3 n) {
  SurfaceLattice none;
  none.k = ASSM_NO_LATTICE;
  float s = s_scr / s_min;
  if (!(s > 1.0)) return none;
  bool perspective = frame.camera_pos.w > 0.0;
  float z_pe = perspective ? -(frame.view * vec4(x, 1.0)).z : 1.0;
  vec3 to_eye = perspective ? normalize(frame.camera_pos.xyz - x) : -frame.camera_dir.xyz;
  float n_dot_v = abs(dot(n, to_eye));
  float pixel = z_pe / frame.screen.x;
  float facing = max(n_dot_v, 1e-6);
  float spacing = min(s * pixel / facing, float(h) * pixel);
  int k = int(ceil(2.0 * log2(spacing)));
  // Cells of sqrt(2) pixels or more across the foreshortened direction,
  // unless that leaves more than the pattern width between samples.
  int within_h = k;
  while (exp2(float(k >> 1)) * facing < 1.41421356 * pixel) ++k;
  if (exp2(0.5 * float(k)) > 1.41421356 * float(h) * pixel) k = within_h;
  return lattice_of(k, n);
}

bool pixel_of(vec3 y, out ivec2 px) {
  vec4 clip = frame.view_proj * vec4(y, 1.0);
  px = ivec2(0);
  if (!(clip.w > 0.0)) return false;
  px = ivec2(floor((clip.xy / clip.w * 0.5 + 0.5) * vec2(frame.size.xy)));
  return true;
}

bool in_image(ivec2 px) { return all(greaterThanEqual(px, ivec2(0))) && all(lessThan(px, ivec2(frame.size.xy))); }

// Section 5.2's choice for pixel px with receiver (x, n): whether it
// computes its visibility (returned), where (`at`), and its lattice (`k`).
bool select_on_surface(float s_scr, float s_min, int h, vec3 x, vec3 n, ivec2 px, out vec3 at, out int k) {
  at = x;
  k = ASSM_NO_LATTICE;
  SurfaceLattice l = surface_lattice(s_scr, s_min, h, x, n);
  if (l.k == ASSM_NO_LATTICE) return true;
  // Surrounding samples beyond the image's border: computed.
  ivec2 size = ivec2(frame.size.xy), q;
  int margin = 3 * h;
  if (any(lessThan(px, ivec2(margin))) || any(greaterThanEqual(px, size - margin))) {
    ivec2 cells[4];
    float weights[4];
    lattice_surrounding(l, x, cells, weights);
    for (int i = 0; i < 4; ++i)
      if (!pixel_of(lattice_centre_on_plane(l, cells[i], x, n), q) || !in_image(q)) return true;
  }
  k = l.k;
  ivec2 c = lattice_cell_of(l, x);
  if (!lattice_holds_sample(l, c)) return false;
  vec3 y = lattice_centre_on_plane(l, c, x, n);
  if (!pixel_of(y, q) || q != px) return false;
  at = y;
  return true;
}
