#include "skinpose/util/allocator.h"

#include <malloc.h>

namespace skinpose {

void keep_freed_memory_for_reuse() {
  mallopt(M_MMAP_MAX, 0);              // no per-allocation mmap: big blocks come from the heap
  mallopt(M_TRIM_THRESHOLD, 1 << 30);  // and stay there when freed (up to 1 GiB free at the top)
}

}  // namespace skinpose
