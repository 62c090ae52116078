#pragma once
/// \file threads.h
/// One place that decides how many threads skinpose's compute uses. LibTorch starts with a
/// single intra-op thread on this machine (its cpuinfo sees one core), so the count is
/// always set explicitly.

#include "skinpose/util/thread_count.h"

namespace skinpose {

/// Sets LibTorch's intra-op thread count (and OpenMP's, which LibTorch uses) to `count`,
/// and OpenBLAS's own pool, where it is the BLAS, to one thread; records it as the
/// requested count (util/thread_count.h).
/// Throws InvalidInputError when `count` < 1.
void set_thread_count(int count);

/// LibTorch's current intra-op thread count.
int thread_count();

}  // namespace skinpose
