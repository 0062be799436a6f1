#include "gpu_types.h"

layout(std140, binding = ASSM_UBO_FRAME) uniform FrameBlock { FrameParams frame; };
layout(std140, binding = ASSM_UBO_LIGHT) uniform LightBlock { LightParams light; };

const float PI = 3.14159265358979;
