// Turns the selection's counts into indirect dispatch arguments.
#include "common.glsl"
#include "penumbra_list.glsl"

layout(local_size_x = 1) in;

void main() {
  list.pixel_dispatch.xyz = uvec3((list.pixel_dispatch.w + uint(ASSM_LIST_GROUP) - 1u) / uint(ASSM_LIST_GROUP), 1u, 1u);
  list.block_dispatch.xyz = uvec3(list.block_dispatch.w, 1u, 1u);
}
