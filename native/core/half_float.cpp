// Highway's per-target compilation: this file includes itself once per
// SIMD target through foreach_target.h (see half_float.h).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "core/half_float.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include "core/half_float.h"

#include <glm/gtc/packing.hpp>

HWY_BEFORE_NAMESPACE();
namespace assm::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

void WidenHalves(const std::uint16_t* in, float* out, std::size_t n) {
  std::size_t i = 0;
#if HWY_ARCH_X86 && HWY_TARGET <= HWY_AVX2
  // F16C's conversion, exact. Highway emulates it on the targets below
  // AVX2, where its emulation turns infinities and NaNs into finite
  // numbers: those take the scalar loop.
  const hn::ScalableTag<float> df;
  const hn::Rebind<hwy::float16_t, decltype(df)> dh;
  const std::size_t lanes = hn::Lanes(df);
  for (; i + lanes <= n; i += lanes)
    hn::StoreU(hn::PromoteTo(df, hn::LoadU(dh, reinterpret_cast<const hwy::float16_t*>(in + i))), df, out + i);
#endif
  for (; i < n; ++i) out[i] = glm::unpackHalf1x16(in[i]);
}

}  // namespace assm::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace assm {
HWY_EXPORT(WidenHalves);

void widen_halves(const std::uint16_t* in, float* out, std::size_t n) {
  HWY_DYNAMIC_DISPATCH(WidenHalves)(in, out, n);
}

}  // namespace assm
#endif
