// Section 5.1, the light-space multi-resolution: z_occ, the continuous
// level lambda of eq. (3) and the blending of two HSM levels. Included by
// soft_visibility.glsl; the CPU twin is native/core/adaptive_visibility.cpp.

// Section 5.1's z_occ: a bilinear filtering of the occluder depths in the
// HSM level that the conservative kernel width w (level-0 texels) selects by
// eq. (2), in x (0 when no occluder texel is near p'), and in y the bilinear
// weight of the texels that occlude p (core OccluderDepth). An occluder
// texel occludes p at that level (occluded(), the level's texels and bias):
// a coarse min depth also holds p's own sloping surface, which would put
// z_occ at p. `r` is at level 0.
vec2 occluder_depth(Receiver r0, float w, float tk) {
  int top = hsm_top();
  int l0 = clamp(int(floor(log2(max(w / tk, 1.0)))), 0, top);
  Receiver r = at_level(r0, l0);
  vec2 c = image_coords(r, r.p) - 0.5;
  vec2 f = c - floor(c);
  ivec2 i0 = ivec2(floor(c));
  float sum = 0.0, weight = 0.0;
  for (int k = 0; k < 4; ++k) {
    ivec2 t = i0 + ivec2(k & 1, k >> 1);
    float z = hsm_at(r, l0, t).x;
    float wk = ((k & 1) == 1 ? f.x : 1.0 - f.x) * ((k >> 1) == 1 ? f.y : 1.0 - f.y);
    if (wk > 0.0 && z < -r.p.z - r.bias && above_planes(r, sample_position(r, vec2(t) + 0.5, z))) {
      sum += wk * z;
      weight += wk;
    }
  }
  return weight > 0.0 ? vec2(sum / weight, min(weight, 1.0)) : vec2(0.0);
}

// Section 5.1: the continuous level lambda of eq. (3) from z_occ, held at
// most ASSM_LEVEL_SLACK levels finer than eq. (2)'s level of the
// conservative width w: z_occ, the occluder depth over p', can be far
// deeper than the kernel's z_min (a receiver at the foot of a tall
// occluder), and the finest level would then loop over a kernel of w texels
// where section 5.2 relies on it being bounded (at most 2^(1 + slack) tk).
// Off the occluder w~k is the conservative w, weighted by the occluder
// texels' coverage (adaptive_level in core/adaptive_visibility.cpp): lambda
// is then continuous as p crosses the occluder's outline.
float continuous_level(Receiver r, float w, float tk, vec2 occ) {
  float w_smooth = w;  // no occluder texel near p': the conservative width
  if (occ.x > 0.0)
    w_smooth = occ.y * 2.0 * max(light.half_x, light.half_y) * r.kscale *
                   (depth_term(r, occ.x) - depth_term(r, -r.p.z)) * r.res / (2.0 * r.tan) +
               (1.0 - occ.y) * w;
  float lambda = max(log2(max(w_smooth, 1e-9) / tk), log2(max(w, 1e-9) / tk) - ASSM_LEVEL_SLACK);
  return clamp(lambda, 0.0, float(hsm_top()));
}

// tk of eq. (2); 0 in the settings turns the light-space multi-resolution off.
float kernel_threshold() { return light.kernel_threshold > 0.0 ? light.kernel_threshold : 1e30; }

// Section 5.1's pseudo-code: level la = floor(lambda), and within beta of a
// level change the neighbouring level lb with weight wb (lb = -1: none). The
// paper's second weight reads (d / beta) / 2, which exceeds 1 near d = 1;
// (1 - (1 - d) / beta) / 2 meets the next level's (1 - d' / beta) / 2 at 1/2,
// so the result is continuous.
void blend_levels(float lambda, float beta, out int la, out int lb, out float wb) {
  int top = hsm_top();
  la = min(int(floor(lambda)), top);
  float d = lambda - float(la);
  lb = -1;
  wb = 0.0;
  if (d < beta && la > 0) {
    lb = la - 1;
    wb = (1.0 - d / beta) / 2.0;
  } else if (1.0 - d < beta && la < top) {
    lb = la + 1;
    wb = (1.0 - (1.0 - d) / beta) / 2.0;
  }
}

