in float v_depth;
layout(location = 0) out float out_depth;
void main() { out_depth = v_depth; }
