#include "skinpose/util/notice.h"

#include <cstdio>
#include <mutex>

namespace skinpose {

namespace {

std::mutex& sink_mutex() {
  static std::mutex mutex;
  return mutex;
}

NoticeSink& current_sink() {
  static NoticeSink sink;
  return sink;
}

}  // namespace

void set_notice_sink(NoticeSink sink) {
  const std::lock_guard lock(sink_mutex());
  current_sink() = std::move(sink);
}

void notice(std::string_view message) {
  const std::lock_guard lock(sink_mutex());
  if (current_sink()) {
    current_sink()(message);
  } else {
    std::fprintf(stderr, "skinpose: note: %.*s\n", static_cast<int>(message.size()), message.data());
  }
}

}  // namespace skinpose
