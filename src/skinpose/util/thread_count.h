#pragma once
/// \file thread_count.h
/// How many threads the user asked for (`--threads`), without LibTorch: the commands that
/// need no network (generate, info, render) run in a binary that never loads it.
/// runtime/threads.h applies the same count to LibTorch.

namespace skinpose {

/// The number of hardware threads, at least 1.
int hardware_thread_count();

/// Records `count` for requested_thread_count(). Throws InvalidInputError when `count` < 1.
void set_requested_thread_count(int count);

/// The count last requested, else hardware_thread_count().
int requested_thread_count();

}  // namespace skinpose
