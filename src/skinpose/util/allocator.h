#pragma once
/// \file allocator.h
/// glibc returns every block over 32 MiB to the kernel on free and page-faults it back on
/// the next allocation; the networks allocate and free ~100 MB tensors many times a step,
/// which made a training step several times slower (sys time ~ user time, measured with
/// bench/nn_bench.cpp). Keeping freed memory in the heap fixes that.

namespace skinpose {

/// Serves large allocations from the heap and never trims it. Call once, early in main.
void keep_freed_memory_for_reuse();

}  // namespace skinpose
