#pragma once
// The innermost test of the contour walk (section 4.1, figure 4): which of
// 64 consecutive shadow-map samples of one row occlude the receiver. One
// Highway kernel, dispatched at run time to the widest SIMD the CPU has
// (SSE4, AVX2, AVX-512), that writes the bits straight from the vector
// compares. Every target does the same IEEE single-precision operations in
// the same order (the file is compiled without FMA contraction), so the bits
// do not depend on the machine.
#include <cstddef>
#include <cstdint>

namespace assm {

inline constexpr int kRowSamples = 64;

// One plane of Receiver::occluded_by in float (OcclusionTest in
// soft_visibility.cpp): the sample of depth z at NDC x = x_lo + k texel
// (and the row's y folded into `a`) is above it when
// (kx x + a) z' - nz z > plane, z' = z (1 for an orthographic map).
struct RowPlane {
  float kx, a, nz, plane;
};

// The sample occludes when z < z_limit and it is above the tangent plane,
// and above the facet's where has_facet.
struct RowTerms {
  RowPlane tangent;
  float texel, x_lo, z_limit;
  bool ortho;
  RowPlane facet{};
  bool has_facet = false;
  // Samples wanted (a kernel's row is often shorter than 64): whole
  // vectors of lanes past them are not tested (their bits are 0), so z
  // needs them only up to the end of the vector holding the last.
  int count = kRowSamples;
};

struct RowBits {
  std::uint64_t occluding = 0;  // bit k: sample x_lo + k occludes (in float)
  std::uint64_t unsure = 0;     // bit k: float's rounding could have decided it (either plane)
};

// z: kRowSamples depths.
RowBits row_test(const RowTerms& terms, const float* z);

// row_test on `rows` rows at once (a band of the walk, one dispatch): row r
// has the depths z + r stride and its planes' a (the row's y folded in)
// a_tangent[r] and a_facet[r] (read where terms.has_facet); every other
// term is terms'. out[r]: the bits row_test gives for that row.
void row_test_rows(const RowTerms& terms, const float* a_tangent, const float* a_facet, const float* z,
                   size_t stride, int rows, RowBits* out);

// The name of the SIMD target row_test runs on (Highway's, e.g. "AVX2").
const char* row_test_target();

}  // namespace assm
