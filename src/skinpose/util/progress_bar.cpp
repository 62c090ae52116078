#include "skinpose/util/progress_bar.h"

#include <unistd.h>

#include <algorithm>

#include <fmt/format.h>

namespace skinpose {

ProgressBar::ProgressBar(std::string label, long long total, std::FILE* stream, long long already_done)
    : label_(std::move(label)),
      total_(std::max(total, 1LL)),
      already_done_(std::clamp(already_done, 0LL, total_)),
      stream_(stream),
      interactive_(stream != nullptr && isatty(fileno(stream)) != 0),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_ - std::chrono::seconds(1)) {}

ProgressBar::~ProgressBar() {
  // An exception unwinding past the bar still leaves the terminal on a fresh line.
  if (!finished_ && interactive_) std::fputc('\n', stream_);
}

std::string ProgressBar::format_duration(double seconds) {
  if (seconds < 60.0) return fmt::format("{:.1f}s", seconds);
  const long long whole = static_cast<long long>(seconds + 0.5);
  if (whole < 3600) return fmt::format("{}m{:02}s", whole / 60, whole % 60);
  return fmt::format("{}h{:02}m", whole / 3600, (whole % 3600) / 60);
}

void ProgressBar::update(long long done, const std::string& status) {
  const auto now = std::chrono::steady_clock::now();
  if (interactive_) {
    if (now - last_draw_ < std::chrono::milliseconds(200)) return;
  } else {
    if (done >= total_) return;  // finish() prints the final line
    const long long decile = done * 10 / total_;
    if (decile == last_logged_decile_) return;
    last_logged_decile_ = decile;
  }
  last_draw_ = now;
  draw(done, status, false);
}

void ProgressBar::finish(const std::string& status) {
  if (finished_) return;
  draw(total_, status, true);
  finished_ = true;
}

void ProgressBar::draw(long long done, const std::string& status, bool final) {
  if (stream_ == nullptr) return;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = elapsed > 0.0 ? static_cast<double>(std::max(done - already_done_, 0LL)) / elapsed : 0.0;
  const double fraction = std::clamp(static_cast<double>(done) / static_cast<double>(total_), 0.0, 1.0);
  const std::string timing = final ? fmt::format("in {}", format_duration(elapsed))
                                   : fmt::format("ETA {}", rate > 0.0 ? format_duration(static_cast<double>(total_ - done) / rate) : "?");
  std::string line;
  if (interactive_) {
    constexpr int kWidth = 28;
    const int filled = static_cast<int>(fraction * kWidth);
    line = fmt::format("\r{} [{}{}] {}/{} {:.1f}/s {}", label_, std::string(filled, '#'), std::string(kWidth - filled, '.'), done,
                       total_, rate, timing);
  } else {
    line = fmt::format("{} {:3.0f}% {}/{} {:.1f}/s {}", label_, 100.0 * fraction, done, total_, rate, timing);
  }
  if (!status.empty()) line += "  " + status;
  if (interactive_) line += "\x1b[K";  // clear what a longer previous line left
  if (final || !interactive_) line += "\n";
  std::fputs(line.c_str(), stream_);
  std::fflush(stream_);
}

}  // namespace skinpose
