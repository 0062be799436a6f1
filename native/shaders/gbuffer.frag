#include "gpu_types.h"
layout(std140, binding = ASSM_UBO_FRAME) uniform FrameBlock { FrameParams frame; };
uniform bool u_mirrored;  // the model matrix flips handedness
uniform bool u_cast_shadow;  // the instance casts shadows (Blender's visible_shadow)
uniform vec4 u_albedo;  // the material's (the mesh is drawn one material at a time)

in vec3 v_world;
in vec3 v_normal;
layout(location = 0) out vec4 out_position;  // xyz world, w coverage
layout(location = 1) out vec4 out_normal;    // xyz unit world normal facing the eye
layout(location = 2) out vec4 out_albedo;
layout(location = 3) out vec4 out_facet;     // xyz unit world normal of the triangle, on n's side

void main() {
  vec3 n = normalize(v_normal);
  // Two-sided shading as in Cycles: a back face is shaded with its normal
  // flipped towards the viewer.
  if (gl_FrontFacing == u_mirrored) n = -n;
  // The triangle's own plane: its world position's screen derivatives lie
  // in it (helper invocations extrapolate the same plane). On the side the
  // eye sees, as n is; the shading normal where the two agree (see
  // Receiver::facet in core/soft_visibility.h for what it bounds).
  vec3 f = cross(dFdx(v_world), dFdy(v_world));
  vec3 eye = frame.camera_pos.w > 0.0 ? frame.camera_pos.xyz - v_world : -frame.camera_dir.xyz;
  float fl = length(f);
  f = fl > 0.0 ? f / fl : n;
  if (dot(f, eye) < 0.0) f = -f;
  // An object that casts no shadow does not shadow itself either: light
  // below its facets then passes through it, as Cycles' rays do.
  if (!(dot(f, n) < ASSM_FACET_SAME_COS) || !u_cast_shadow) f = n;
  out_position = vec4(v_world, 1.0);
  out_normal = vec4(n, 0.0);
  out_facet = vec4(f, 0.0);
  out_albedo = u_albedo;
}
