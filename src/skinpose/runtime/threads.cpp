#include "skinpose/runtime/threads.h"

#include <thread>

#include <ATen/Parallel.h>
#include <fmt/format.h>

#include "skinpose/util/error.h"

namespace skinpose {

int hardware_thread_count() {
  const unsigned count = std::thread::hardware_concurrency();
  return count == 0 ? 1 : static_cast<int>(count);
}

void set_thread_count(int count) {
  if (count < 1) {
    throw InvalidInputError(fmt::format("--threads: expected a count of at least 1, got {}", count));
  }
  at::set_num_threads(count);
}

int thread_count() { return at::get_num_threads(); }

}  // namespace skinpose
