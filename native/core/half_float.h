#pragma once
// IEEE binary16 to binary32, exact (every half is a float, infinities and
// NaNs included): the CPU backend reads the G-buffer's half-float targets
// back raw and widens them itself, with F16C where the CPU has it. On
// llvmpipe, reading a 640x480 RGBA16F target as GL_FLOAT took 0.61 ms
// (its conversion), as GL_HALF_FLOAT 0.13 ms.
#include <cstddef>
#include <cstdint>

namespace assm {

void widen_halves(const std::uint16_t* in, float* out, std::size_t n);

}  // namespace assm
