#include "skinpose/util/thread_count.h"

#include <atomic>
#include <thread>

#include <fmt/format.h>

#include "skinpose/util/error.h"

namespace skinpose {

namespace {
std::atomic<int> requested{0};  // 0: none requested
}  // namespace

int hardware_thread_count() {
  const unsigned count = std::thread::hardware_concurrency();
  return count == 0 ? 1 : static_cast<int>(count);
}

void set_requested_thread_count(int count) {
  if (count < 1) throw InvalidInputError(fmt::format("--threads: expected a count of at least 1, got {}", count));
  requested = count;
}

int requested_thread_count() {
  const int count = requested;
  return count > 0 ? count : hardware_thread_count();
}

}  // namespace skinpose
