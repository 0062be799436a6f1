// reserve_large (core/large_buffer.h): only capacity changes; the elements
// and, where the capacity suffices, the buffer itself are kept.
#include "core/large_buffer.h"

#include <gtest/gtest.h>

#include <numeric>

namespace assm {
namespace {

TEST(LargeBufferTest, ReserveKeepsTheElementsAndOnlyGrows) {
  for (const size_t n : {size_t(1000), size_t(3) << 20}) {  // below and above the huge-page size
    std::vector<float> v(100);
    std::iota(v.begin(), v.end(), 0.0f);
    reserve_large(v, n);
    EXPECT_GE(v.capacity(), n);
    ASSERT_EQ(v.size(), 100u);
    for (size_t i = 0; i < v.size(); ++i) EXPECT_EQ(v[i], float(i));
    const float* data = v.data();
    reserve_large(v, n / 2);  // enough already: the same buffer
    EXPECT_EQ(v.data(), data);
    v.resize(n, 7.0f);  // fills in place
    EXPECT_EQ(v.data(), data);
    EXPECT_EQ(v[n - 1], 7.0f);
    EXPECT_EQ(v[99], 99.0f);
  }
}

}  // namespace
}  // namespace assm
