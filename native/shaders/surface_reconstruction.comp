// Section 5.2's reconstruction on the surface: each pixel of a lattice
// takes the bilinear interpolation of its four surrounding samples in the
// lattice's coordinates, where they are all found; the others stay gaps
// for the pull-push. CPU reference: core/surface_lattice.cpp lattice_value
// (keep the two in step). Reads copies of the v-buffer and weights, writes
// the buffers themselves.
#include "common.glsl"
#include "surface_lattice.glsl"

layout(local_size_x = ASSM_COMPUTE_GROUP, local_size_y = ASSM_COMPUTE_GROUP) in;
layout(binding = ASSM_TEX_POSITION) uniform sampler2D g_position;
layout(binding = ASSM_TEX_NORMAL) uniform sampler2D g_normal;
layout(binding = ASSM_TEX_V_BUFFER) uniform sampler2D v_in;
layout(binding = ASSM_TEX_WEIGHT) uniform sampler2D weight_in;
layout(rgba32f, binding = ASSM_IMG_SAMPLE) uniform readonly image2D samples;
layout(r32f, binding = ASSM_IMG_V_BUFFER) uniform writeonly image2D v_buffer;
layout(r32f, binding = ASSM_IMG_WEIGHT) uniform writeonly image2D weight;

void main() {
  ivec2 px = ivec2(gl_GlobalInvocationID.xy);
  if (!in_image(px)) return;
  int k = int(imageLoad(samples, px).w);
  if (k == ASSM_NO_LATTICE) return;
  vec3 x = texelFetch(g_position, px, 0).xyz;
  vec3 n = texelFetch(g_normal, px, 0).xyz;  // its length does not matter here
  SurfaceLattice l = lattice_of(k, n);
  ivec2 cells[4];
  float weights[4];
  lattice_surrounding(l, x, cells, weights);
  // The tangent plane's points clip(x) + du cu + dv cv (the projection is
  // linear in homogeneous coordinates), as the CPU reference computes them.
  mat4 m = frame.view_proj;
  vec4 cx = m * vec4(x, 1.0);
  float inv_na = 1.0 / n[l.a];
  vec4 cu = m[l.u] - (n[l.u] * inv_na) * m[l.a], cv = m[l.v] - (n[l.v] * inv_na) * m[l.a];
  vec2 uv = lattice_coords(l, x), size = vec2(frame.size.xy);
  float inv_cell = 1.0 / l.cell, n2 = dot(n, n);
  float sum = 0.0;
  for (int s = 0; s < 4; ++s) {
    vec2 d = (vec2(cells[s]) + 0.5) * l.cell - uv;
    vec4 clip = cx + d.x * cu + d.y * cv;
    if (!(clip.w > 0.0)) return;
    ivec2 q = ivec2(floor((clip.xy / clip.w * 0.5 + 0.5) * size));
    if (!in_image(q) || !(texelFetch(weight_in, q, 0).r >= 1.0)) return;
    // The pixel must show this cell of the same surface.
    vec4 xo = texelFetch(g_position, q, 0);
    vec3 no = texelFetch(g_normal, q, 0).xyz;
    float ya = x[l.a] - (n[l.u] * d.x + n[l.v] * d.y) * inv_na;
    float cos_no = dot(no, n);  // > |no| |n| / 2: within 60 degrees
    if (!(xo.w > 0.0) || ivec2(floor(lattice_coords(l, xo.xyz) * inv_cell)) != cells[s] ||
        !(abs(xo[l.a] - ya) <= l.cell) || !(cos_no > 0.0 && 4.0 * cos_no * cos_no > dot(no, no) * n2))
      return;
    sum += weights[s] * texelFetch(v_in, q, 0).r;
  }
  imageStore(v_buffer, px, vec4(sum));
  imageStore(weight, px, vec4(1.0));
}
