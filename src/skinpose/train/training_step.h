#pragma once
/// \file training_step.h
/// One optimisation step of one of the seed's three stages (§4): which networks train,
/// the loss of eq. (15) with the stage's weights, clipping, the optimizer's step.
///   stage 1: rigging only, L = L_s + L_c                       (α = β = 1)
///   stage 2: rigging frozen, L = L_v + 5e-4 · L_e              (γ = 1, δ = 5e-4)
///   stage 3: everything, L = 0.1 L_s + 0.1 L_c + L_v + 5e-4 L_e

#include <vector>

#include <torch/optim/optimizer.h>
#include <torch/types.h>

#include "skinpose/nn/skinpose_model.h"
#include "skinpose/train/data_parallel.h"
#include "skinpose/train/training_batch.h"

namespace skinpose {

struct StageSettings {
  int stage = 1;
  double alpha = 1, beta = 1, gamma = 0, delta = 0;  ///< eq. (15)
  double learning_rate = 1e-4;
  bool train_rigging = true;
  bool train_transfer = false;
  bool weight_support = true;  ///< add weight_support_loss to eq. (17) (ours; see losses.h)
  /// The GT-index variant (the paper's Table 3): while the rig trains, Sparse-Softmax keeps
  /// the ground truth's top K joints instead of its own.
  bool ground_truth_top_k = false;
};
/// The paper's weights and learning rates for stage 1, 2 or 3.
StageSettings stage_settings(int stage);

/// The loss terms of one forward pass; those the stage does not use are zero.
struct StageLosses {
  torch::Tensor total, weights, joints, vertices, edges;
};

/// One forward pass of both networks (the rig frozen where the stage says so) and eq. (15).
StageLosses stage_losses(SkinposeModel& model, const TrainingBatch& batch, const StageSettings& stage);

/// The parameters the stage trains.
std::vector<torch::Tensor> stage_parameters(SkinposeModel& model, const StageSettings& stage);

/// zero_grad, stage_losses, backward, the gradients averaged over the ranks where `parallel`
/// is given (before clipping, so every replica clips the same global gradient),
/// gradient-norm clipping at `gradient_clip`, step.
StageLosses training_step(SkinposeModel& model, torch::optim::Optimizer& optimizer, const TrainingBatch& batch, const StageSettings& stage,
                          double gradient_clip, DataParallel* parallel = nullptr);

}  // namespace skinpose
