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

// Eq. (6)'s pattern on the surface: surface_lattice.glsl.
#include "surface_lattice.glsl"
