// Section 4 on the GPU: the light centre's test of figure 5b and the walk
// over the kernel's blocks that adds each contour edge's radial integral.
// Included by soft_visibility.glsl; the CPU twin is contour_visibility in
// native/core/soft_visibility.cpp.

// --- section 4: contours + radial integration --------------------------------
Lifted lift(Receiver r, ivec2 block, vec2 local, int holder) {
  float z = depth_at(r, holder_texel(block, holder));
  vec2 uv = vec2(block) + 1.0 + 0.5 * local;
  return lift_point(r, sample_position(r, uv, z));
}

// The light centre's visibility (figure 5b): the contour of the block of
// four samples around p', not a plain depth test.
bool light_centre_occluded(Receiver r, float t) {
  vec2 c = image_coords(r, r.p);
  ivec2 b0 = ivec2(floor(c - 0.5));
  vec2 q = 2.0 * (c - (vec2(b0) + 1.0));
  uint m0 = block_mask(r, b0);
  bool inside = m0 == 15u;
  int base = int(m0) * ASSM_RULE_SIZE;
  for (int e = 0; e < CONTOUR[base] && !inside; ++e) {
    float s = e == 0 ? 1.0 : -1.0;
    vec2 a = s * vec2(float(CONTOUR[base + 1]) + float(CONTOUR[base + 2]) * t,
                      float(CONTOUR[base + 3]) + float(CONTOUR[base + 4]) * t);
    vec2 bb = s * vec2(float(CONTOUR[base + 6]) + float(CONTOUR[base + 7]) * t,
                       float(CONTOUR[base + 8]) + float(CONTOUR[base + 9]) * t);
    inside = cross2(bb - a, q - a) < 0.0;
  }
  return inside;
}

// The centre test (figure 5b) works in the image, the integration on the
// light plane; where a contour edge near p' joins samples of different
// depths the two can disagree, and the sum then lands a whole light outside
// [0, 1] (seen as bright seams along hard-shadow borders). The edges' sum is
// -occluded when the centre is visible and +visible when it is not, so the
// other start is the consistent one there. `v` is (start + sum) / full.
float reconcile_centre(float v, bool centre_occluded) {
  const float slack = ASSM_CENTRE_SLACK;
  if (!centre_occluded && v > 1.0 + slack) return v - 1.0;
  if (centre_occluded && v < -slack) return v + 1.0;
  return v;
}

// The kernel's blocks in tiles of 8x8 (tiles without occluders skipped by
// HSM level 3), enumerated by a cursor = tile * 64 + block so that work can
// stop after `budget` iterations and resume in the next dispatch.
struct KernelWalk {
  ivec2 lo, hi, t0, tiles;
};

KernelWalk kernel_walk(ivec2 lo, ivec2 hi) {
  KernelWalk k;
  k.lo = lo;
  k.hi = hi;
  k.t0 = lo & ~7;
  k.tiles = max((hi - k.t0) / 8 + 1, ivec2(0));
  return k;
}

// Section 4: adds the contour edges' radial integrals to `visible`, from the
// block `cursor` on; true when the whole kernel is done.
bool ssm_resume(Receiver r, vec2 h, float t, int integral, inout float visible, inout int cursor, int budget) {
  vec2 c = image_coords(r, r.p);
  // Blocks whose samples all lie outside the map (+inf: no contour) are left
  // out, so a kernel far wider than the map walks no more than the map.
  vec2 lo, hi;  // the samples read; block i holds samples i and i + 1
  kernel_box(r, c, h, lo, hi);
  KernelWalk k = kernel_walk(ivec2(lo), ivec2(hi) - 1);
  int total = k.tiles.x * k.tiles.y * 64;
  ivec2 prev = ivec2(-1 << 30);
  uint prev_right = 0u;
  while (cursor < total) {
    if (g_iter > budget) return false;
    int tile = cursor / 64;
    ivec2 origin = k.t0 + 8 * ivec2(tile % k.tiles.x, tile / k.tiles.x);
    if ((cursor & 63) == 0 && (tile_is_empty(r, origin) || tile_is_full(r, origin))) {
      cursor += 64;
      continue;
    }
    ivec2 blk = origin + ivec2(cursor & 7, (cursor >> 3) & 7);
    ++cursor;
    ++g_iter;
    if (any(lessThan(blk, k.lo)) || any(greaterThan(blk, k.hi))) continue;
    // Blocks along a row share a column of samples: reuse its two bits.
    uint left = blk == prev + ivec2(1, 0)
                    ? prev_right
                    : uint(occluded(r, blk)) | uint(occluded(r, blk + ivec2(0, 1))) << 3;
    uint m = left | uint(occluded(r, blk + ivec2(1, 0))) << 1 | uint(occluded(r, blk + ivec2(1, 1))) << 2;
    prev = blk;
    prev_right = (m >> 1 & 1u) | (m >> 2 & 1u) << 3;
    if (m == 0u || m == 15u) continue;
    int rule = int(m) * ASSM_RULE_SIZE;
    for (int e = 0; e < CONTOUR[rule]; ++e) {
      float s = e == 0 ? 1.0 : -1.0;  // the second edge by central symmetry
      vec2 la = s * vec2(float(CONTOUR[rule + 1]) + float(CONTOUR[rule + 2]) * t,
                         float(CONTOUR[rule + 3]) + float(CONTOUR[rule + 4]) * t);
      vec2 lb = s * vec2(float(CONTOUR[rule + 6]) + float(CONTOUR[rule + 7]) * t,
                         float(CONTOUR[rule + 8]) + float(CONTOUR[rule + 9]) * t);
      int ha = (CONTOUR[rule + 5] + 2 * e) % 4, hb = (CONTOUR[rule + 10] + 2 * e) % 4;
      vec2 a, b;
      if (bounded_edge(r, lift(r, blk, la, ha), lift(r, blk, lb, hb), a, b)) visible += edge_contribution(r, a, b, integral);
    }
  }
  return true;
}

