#pragma once
/// \file training_log.h
/// The trainer's OUT.log.jsonl: one JSON line per logged step and per validation. A run
/// resumed from its checkpoint repeats the steps after it, so the log is first cut back to
/// the checkpoint: it then reads as one uninterrupted run, however often training was killed.

#include <filesystem>
#include <vector>

#include "skinpose/train/checkpoint.h"

namespace skinpose {

/// Keeps the lines of `log` up to `position` (`stages`: TrainOptions::stages, to place each
/// line's stage) and drops any line cut short by a kill, rewriting the file atomically.
/// A missing log stays missing.
void trim_training_log(const std::filesystem::path& log, const std::vector<int>& stages, const Checkpoint& position);

}  // namespace skinpose
