#pragma once
/// \file checkpoint.h
/// Training checkpoints: where a run is (stage, step, best so far), the weights with their
/// fingerprint and Adam's state, written atomically so a kill at any moment leaves the
/// previous checkpoint whole. Resuming from one is exact.

#include <filesystem>

#include <torch/optim/adam.h>
#include <torch/types.h>

#include "skinpose/nn/skinpose_model.h"

namespace skinpose {

struct Checkpoint {
  long long stage_index = 0;  ///< into TrainOptions::stages
  long long step = 0;         ///< steps done in that stage
  double best = 1e30;         ///< the stage's best objective so far
};

void save_checkpoint(const std::filesystem::path& path, SkinposeModel& model, torch::optim::Adam& optimizer, const Checkpoint& checkpoint);

/// Loads onto `device`, whichever device wrote it; `optimizer` may be null (weights only).
/// Throws ParseError (not a checkpoint, truncated, damaged weights) or InvalidInputError
/// (another network config), naming the file.
Checkpoint load_checkpoint(const std::filesystem::path& path, SkinposeModel& model, torch::optim::Adam* optimizer, const torch::Device& device);

}  // namespace skinpose
