#pragma once
/// \file progress_bar.h
/// Progress of long work on stderr: count, rate and ETA. On a terminal the bar redraws in
/// place a few times a second; elsewhere (CI logs, pipes) it prints a line every ~10%.

#include <chrono>
#include <cstdio>
#include <string>

namespace skinpose {

class ProgressBar {
 public:
  /// `total` items, described by `label` ("pairs", "steps"); a null stream draws nothing.
  /// `already_done` items were finished before (a resumed run): the rate and ETA count
  /// only what this bar sees done.
  ProgressBar(std::string label, long long total, std::FILE* stream = stderr, long long already_done = 0);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  /// Marks `done` items complete (absolute count); `status` is shown after the rate.
  void update(long long done, const std::string& status = "");
  /// Draws the final state and ends the line.
  void finish(const std::string& status = "");

  /// "1m05s", "3.2s": durations for people.
  static std::string format_duration(double seconds);

 private:
  void draw(long long done, const std::string& status, bool final);

  std::string label_;
  long long total_;
  long long already_done_;
  std::FILE* stream_;
  bool interactive_;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
  long long last_logged_decile_ = -1;
};

}  // namespace skinpose
