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

// Eq. (5)'s camera terms at world point x with normal n: |n . v| / z_pe.
float view_factor(vec3 x, vec3 n) {
  bool perspective = frame.camera_pos.w > 0.0;
  vec3 v = perspective ? normalize(frame.camera_pos.xyz - x) : -frame.camera_dir.xyz;
  float z_pe = perspective ? -(frame.view * vec4(x, 1.0)).z : 1.0;
  return abs(dot(n, v)) / z_pe;
}

// Eq. (4) and (5) at penumbra receiver r (world point x, normal nw), from
// its kernel half-size h (eq. 1) and z_occ (section 5.1).
float receiver_penumbra_size(Receiver r, vec3 x, vec3 nw, vec2 h, float z_occ) {
  // Eq. (4) with the light's smaller width (an underestimate only adds
  // samples); where no occluder texel is near p' the kernel's z_min of
  // eq. (1) stands for z_occ, the closest occluder as in the paper.
  float zp = -r.p.z, texel = 2.0 * r.tan * (r.ortho ? 1.0 : zp) / r.res;  // at the receiver
  float s_obj = z_occ > 0.0 ? penumbra_object_size(2.0 * min(light.half_x, light.half_y), zp, z_occ)
                            : kernel_penumbra_size(2.0 * min(h.x, h.y), zp, r.tan, r.res);
  // The sun's penumbra grows as tan * (z_p - z_occ); the map is orthographic.
  if (r.ortho) s_obj = z_occ > 0.0 ? 2.0 * min(light.half_x, light.half_y) * (zp - z_occ) : 2.0 * min(h.x, h.y) * texel;
  return frame.screen.x * s_obj * view_factor(x, normalize(nw));
}

// Eq. (6)'s pattern on the surface: surface_lattice.glsl.
#include "surface_lattice.glsl"
