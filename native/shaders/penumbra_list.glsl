// Section 6's packed penumbra pixels, written by penumbra_selection.comp and
// read by soft_visibility.comp through indirect dispatches.
layout(std430, binding = ASSM_SSBO_PENUMBRA_LIST) buffer PenumbraList {
  PenumbraListHeader list;  // gpu_types.h
  uint pixels[];            // x | y << 16, each sparse block's run contiguous
};
layout(std430, binding = ASSM_SSBO_PENUMBRA_BLOCKS) buffer PenumbraBlocks { uint blocks[]; };  // bx | by << 16

uint pack_xy(ivec2 p) { return uint(p.x) | (uint(p.y) << 16); }
ivec2 unpack_xy(uint v) { return ivec2(int(v & 0xFFFFu), int(v >> 16)); }
