// Section 5.2's view-dependent selection; CPU reference in
// native/core/screen_selection.cpp (keep the two in step).

// Eq. (4): object-space penumbra width from the smooth occluder depth.
float penumbra_object_size(float light_width, float z_p, float z_occ) {
  return light_width * (z_p - z_occ) / z_occ;
}

// Eq. (4) with the kernel's z_min, from the smaller kernel width of eq. (1)
// in texels: w_l (z_p - z_min) / z_min = w z_p 2 tan / resolution.
float kernel_penumbra_size(float kernel_width, float z_p, float tan_half, float resolution) {
  return kernel_width * z_p * 2.0 * tan_half / resolution;
}

// Eq. (5): screen-space size in pixels of a disk of that radius at p, of
// normal n, seen along v (eta from the camera frustum, z_pe camera depth).
float penumbra_screen_size(float s_obj, float eta, float z_pe, float n_dot_v) {
  return eta * s_obj * n_dot_v / z_pe;
}

// Eq. (6), its pattern anchored to the surface (core/screen_selection.h
// selected_on_surface, where the reasons are): the lattice of spacing
// s_scr / s_min pixels (at most h) laid on the surface in world units,
// rounded to a power of sqrt(2); a cell's pixel is the one its centre, on
// the tangent plane at x, projects into.
bool selected_on_surface(float s_scr, float s_min, int h, vec3 x, vec3 n, ivec2 px) {
  float s = s_scr / s_min;
  if (!(s > 1.0)) return true;
  bool perspective = frame.camera_pos.w > 0.0;
  float z_pe = perspective ? -(frame.view * vec4(x, 1.0)).z : 1.0;
  float pixel = z_pe / frame.screen.x;
  float spacing = pixel * min(s, float(h));
  int k = int(ceil(2.0 * log2(spacing)));
  bool checker = (k & 1) != 0;
  float cell = exp2(floor(0.5 * float(k)));
  if (cell * (checker ? 1.41421356 : 1.0) <= pixel) return true;
  vec3 m = abs(n);
  int a = m.x >= m.y && m.x >= m.z ? 0 : m.y >= m.z ? 1 : 2;
  int u = (a + 1) % 3, v = (a + 2) % 3;
  vec2 uv = vec2(x[u], x[v]);
  vec2 c = floor(uv / cell);
  if (checker && ((int(c.x) + int(c.y)) & 1) != 0) return false;
  vec2 centre = (c + 0.5) * cell;
  vec3 y = x;
  y[u] = centre.x;
  y[v] = centre.y;
  y[a] = x[a] - (n[u] * (centre.x - uv.x) + n[v] * (centre.y - uv.y)) / n[a];
  vec4 clip = frame.view_proj * vec4(y, 1.0);
  if (!(clip.w > 0.0)) return false;
  vec2 p = floor((clip.xy / clip.w * 0.5 + 0.5) * vec2(frame.size.xy));
  return ivec2(p) == px;
}
