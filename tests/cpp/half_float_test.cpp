// The G-buffer's half floats widened on the CPU (core/half_float.h): every
// one of the 65536 halves, on every SIMD target this CPU has, gives glm's
// exact conversion bit for bit (zeros, subnormals and infinities included;
// a NaN stays a NaN, F16C quieting a signalling one), at every alignment
// and with a tail shorter than a vector.
#include "core/half_float.h"

#include <gtest/gtest.h>
#include <hwy/targets.h>

#include <glm/gtc/packing.hpp>

#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

namespace assm {
namespace {

TEST(HalfFloatTest, EveryHalfWidensExactlyOnEveryTarget) {
  std::vector<std::uint16_t> halves(65536 + 7);
  for (size_t i = 0; i < halves.size(); ++i) halves[i] = std::uint16_t(i);
  const std::vector<int64_t> targets = hwy::SupportedAndGeneratedTargets();
  ASSERT_FALSE(targets.empty());
  for (const int64_t target : targets) {
    hwy::SetSupportedTargetsForTest(target);
    for (const size_t offset : {size_t(0), size_t(1), size_t(3)}) {
      const size_t n = 65536 + 7 - offset - 2;  // a tail on every target
      std::vector<float> out(n + 1, -1.0f);
      widen_halves(halves.data() + offset, out.data(), n);
      for (size_t i = 0; i < n; ++i) {
        const std::uint16_t h = halves[offset + i];
        const float want = glm::unpackHalf1x16(h);
        if (std::isnan(want)) {
          ASSERT_TRUE(std::isnan(out[i])) << "half 0x" << std::hex << h << " on " << hwy::TargetName(target);
          continue;
        }
        ASSERT_EQ(std::bit_cast<std::uint32_t>(out[i]), std::bit_cast<std::uint32_t>(want))
            << "half 0x" << std::hex << h << " on " << hwy::TargetName(target) << ", offset " << offset;
      }
      EXPECT_EQ(out[n], -1.0f) << "wrote past the end on " << hwy::TargetName(target);
    }
  }
  hwy::SetSupportedTargetsForTest(0);
}

}  // namespace
}  // namespace assm
