#include <cstdlib>  // with glibc, defines __GLIBC__ (no header above this one did)

#include "heap_policy.hpp"

#ifdef __GLIBC__
#include <malloc.h>
#endif

namespace isopeel {

bool use_large_array_allocator_policy() noexcept {
#ifdef __GLIBC__
  constexpr int kMmapThreshold = 32 << 20;  // glibc's maximum (HEAP_MAX_SIZE / 2 on 64-bit)
  constexpr int kTrimThreshold = 1 << 30;
  const bool mmap_set = mallopt(M_MMAP_THRESHOLD, kMmapThreshold) == 1;
  const bool trim_set = mallopt(M_TRIM_THRESHOLD, kTrimThreshold) == 1;
  return mmap_set && trim_set;
#else
  return false;
#endif
}

}  // namespace isopeel
