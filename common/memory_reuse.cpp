// keep_freed_memory of memory_reuse.h.
#include "common/memory_reuse.h"

#include <malloc.h>

namespace ssao {

void keep_freed_memory() {
    // 32 MB is the largest mmap threshold glibc takes; blocks above it stay
    // mmapped. Setting either value stops glibc's own raising of the
    // threshold, so both are set.
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
}

} // namespace ssao
