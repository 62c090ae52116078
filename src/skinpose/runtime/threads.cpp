#include "skinpose/runtime/threads.h"

#include <ATen/Parallel.h>

// OpenBLAS's own thread pool, where OpenBLAS is the BLAS loaded (weak: null elsewhere).
extern "C" void openblas_set_num_threads(int count) __attribute__((weak));

namespace skinpose {

void set_thread_count(int count) {
  set_requested_thread_count(count);  // throws for a count < 1
  at::set_num_threads(count);
  // The networks' matmuls are small ([4000×64]·[64×128]); OpenBLAS waking its own pool for
  // each while ATen's threads also run made a rigging forward 6× slower on 2 cores
  // (skinpose_nn_bench). ATen's intra-op threads parallelise around single-threaded BLAS calls.
  if (openblas_set_num_threads != nullptr) openblas_set_num_threads(1);
}

int thread_count() { return at::get_num_threads(); }

}  // namespace skinpose
