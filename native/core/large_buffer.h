#pragma once
// Frame-sized buffers (shadow maps and their HSM, read-backs, v-buffers,
// results: megabytes each) on the kernel's transparent huge pages where it
// offers them (Linux's `madvise` mode). Their first touch then takes one
// page fault per 2 MB instead of one per 4 KB: on a virtual machine a 4 KB
// fault costs some 15 microseconds, so a cold 2048^2 map and its HSM (64 MB)
// took 0.25 s to zero, and a result image's fresh vectors cost every frame.
//
// reserve_large(v, n) only allocates (nothing is touched); the caller's
// resize or assign then fills the buffer in place.
#include <cstddef>
#include <cstdint>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace assm {

inline constexpr std::size_t kHugePage = std::size_t(2) << 20;

// Advises the whole 2 MB pages inside [p, p + bytes) (a hint: ignored where
// transparent huge pages are off).
inline void advise_huge_pages(void* p, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  const std::uintptr_t a = (std::uintptr_t(p) + kHugePage - 1) & ~std::uintptr_t(kHugePage - 1);
  const std::uintptr_t b = (std::uintptr_t(p) + bytes) & ~std::uintptr_t(kHugePage - 1);
  if (b > a) madvise(reinterpret_cast<void*>(a), b - a, MADV_HUGEPAGE);
#else
  (void)p;
  (void)bytes;
#endif
}

// Makes v's capacity at least n, a new buffer of n on huge pages where it
// must grow and spans some (its elements are kept).
template <class T, class A>
void reserve_large(std::vector<T, A>& v, std::size_t n) {
  if (v.capacity() >= n) return;
  if (n * sizeof(T) < 2 * kHugePage) {
    v.reserve(n);
    return;
  }
  std::vector<T, A> fresh;
  fresh.reserve(n);
  advise_huge_pages(fresh.data(), n * sizeof(T));
  fresh.insert(fresh.end(), v.begin(), v.end());
  v.swap(fresh);
}

}  // namespace assm
