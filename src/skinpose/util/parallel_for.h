#pragma once
/// \file parallel_for.h
/// Runs independent work items on a few threads. Results must not depend on which thread
/// runs which item: callers write item i's result to slot i.

#include <functional>

namespace skinpose {

/// Calls `work(i)` for every i in [0, count) on up to `threads` threads (the calling thread
/// is one of them). The first exception thrown by any item is rethrown here after all
/// threads stop; remaining items are skipped.
void parallel_for(long long count, int threads, const std::function<void(long long)>& work);

}  // namespace skinpose
