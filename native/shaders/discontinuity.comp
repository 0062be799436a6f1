// Section 5.2's discontinuity buffer: u_mode 0 marks receiver depth, normal
// and coverage discontinuities with a thresholded Sobel filter; modes 1 and
// 2 widen the marks horizontally and vertically by u_radius pixels (the
// largest spacing of the dithering pattern). CPU reference:
// core/screen_selection.cpp discontinuity_mask.
#include "common.glsl"

layout(local_size_x = ASSM_COMPUTE_GROUP, local_size_y = ASSM_COMPUTE_GROUP) in;
layout(binding = ASSM_TEX_POSITION) uniform sampler2D g_position;
layout(binding = ASSM_TEX_NORMAL) uniform sampler2D g_normal;
layout(binding = ASSM_TEX_DISCONTINUITY) uniform sampler2D marks_in;
layout(r8, binding = ASSM_IMG_MARKS) uniform writeonly image2D marks_out;
uniform int u_mode;
uniform int u_radius;

float camera_depth(ivec2 p, out bool covered) {
  vec4 pos = texelFetch(g_position, clamp(p, ivec2(0), ivec2(frame.size.xy) - 1), 0);
  covered = pos.w > 0.0;
  return covered ? -(frame.view * vec4(pos.xyz, 1.0)).z : 0.0;
}

void main() {
  ivec2 px = ivec2(gl_GlobalInvocationID.xy);
  ivec2 size = ivec2(frame.size.xy);
  if (any(greaterThanEqual(px, size))) return;
  float mark = 0.0;
  if (u_mode == 0) {
    bool covered;
    float zc = camera_depth(px, covered);
    bool mixed = false;
    vec2 gz = vec2(0.0);
    mat2x3 gn = mat2x3(0.0);
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        bool c;
        ivec2 q = px + ivec2(dx, dy);
        float z = camera_depth(q, c);
        mixed = mixed || c != covered;
        vec3 n = texelFetch(g_normal, clamp(q, ivec2(0), size - 1), 0).xyz;
        // Sobel: weight 1 or 2 across the row/column through the centre.
        vec2 wgt = vec2(float(dx) * (dy == 0 ? 2.0 : 1.0), float(dy) * (dx == 0 ? 2.0 : 1.0));
        gz += wgt * z;
        gn[0] += wgt.x * n;
        gn[1] += wgt.y * n;
      }
    bool e = mixed;
    if (covered && !mixed)
      e = length(gz) / 8.0 > ASSM_SOBEL_DEPTH * zc ||
          sqrt(dot(gn[0], gn[0]) + dot(gn[1], gn[1])) / 8.0 > ASSM_SOBEL_NORMAL;
    mark = e ? 1.0 : 0.0;
  } else {
    ivec2 axis = u_mode == 1 ? ivec2(1, 0) : ivec2(0, 1);
    for (int d = -u_radius; d <= u_radius && mark == 0.0; ++d) {
      ivec2 q = px + d * axis;
      if (all(greaterThanEqual(q, ivec2(0))) && all(lessThan(q, size))) mark = texelFetch(marks_in, q, 0).r;
    }
  }
  imageStore(marks_out, px, vec4(mark));
}
