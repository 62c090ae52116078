#include "skinpose/train/training_step.h"

#include <fmt/format.h>
#include <torch/nn/utils/clip_grad.h>

#include "skinpose/train/losses.h"
#include "skinpose/util/error.h"

namespace skinpose {

StageSettings stage_settings(int stage) {
  StageSettings s;
  s.stage = stage;
  switch (stage) {
    case 1: s.alpha = 1, s.beta = 1, s.gamma = 0, s.delta = 0, s.learning_rate = 1e-4, s.train_rigging = true, s.train_transfer = false; break;
    case 2: s.alpha = 0, s.beta = 0, s.gamma = 1, s.delta = 5e-4, s.learning_rate = 5e-5, s.train_rigging = false, s.train_transfer = true; break;
    case 3: s.alpha = 0.1, s.beta = 0.1, s.gamma = 1, s.delta = 5e-4, s.learning_rate = 5e-5, s.train_rigging = true, s.train_transfer = true; break;
    default: throw InvalidInputError(fmt::format("--stage: {} is not 1, 2 or 3", stage));
  }
  return s;
}

StageLosses stage_losses(SkinposeModel& model, const TrainingBatch& batch, const StageSettings& stage) {
  const NetworkConfig& config = model->config();
  StageLosses losses;
  const torch::Tensor zero = torch::zeros({}, batch.target.options());
  losses.weights = losses.joints = losses.vertices = losses.edges = zero;
  PoseOptions pose;
  pose.rigs = stage.train_rigging ? RigSource::predicted : RigSource::frozen;
  pose.transfer = stage.gamma > 0 || stage.delta > 0;
  if (stage.ground_truth_top_k && stage.train_rigging) pose.support = torch::cat({batch.source_weights, batch.reference_weights});
  const PosePrediction predicted = model->pose(batch.input, pose);
  if (stage.alpha > 0 || stage.beta > 0) {
    const RigPrediction& rig = predicted.rigs;
    const torch::Tensor truth_weights = torch::cat({batch.source_weights, batch.reference_weights});
    const torch::Tensor truth_joints = torch::cat({batch.source_joints, batch.reference_joints});
    losses.weights = skinning_weight_loss(rig.weights, truth_weights, config.sparse_top_k, config.ablation.cross_entropy);  // eq. (17)
    if (stage.weight_support) losses.weights = losses.weights + weight_support_loss(rig.confidences, truth_weights);
    losses.joints = joint_loss(rig.joints, truth_joints);                                                                 // eq. (18)
  }
  if (pose.transfer) {
    losses.vertices = vertex_loss(predicted.posed, batch.target);                         // eq. (19)
    losses.edges = edge_length_loss(predicted.posed, batch.target, batch.source_edges);  // eq. (20)
  }
  losses.total = stage.alpha * losses.weights + stage.beta * losses.joints + stage.gamma * losses.vertices + stage.delta * losses.edges;
  return losses;
}

std::vector<torch::Tensor> stage_parameters(SkinposeModel& model, const StageSettings& stage) {
  std::vector<torch::Tensor> parameters;
  if (stage.train_rigging) for (auto& p : model->rigging->parameters()) parameters.push_back(p);
  if (stage.train_transfer) for (auto& p : model->transfer->parameters()) parameters.push_back(p);
  return parameters;
}

StageLosses training_step(SkinposeModel& model, torch::optim::Optimizer& optimizer, const TrainingBatch& batch, const StageSettings& stage,
                          double gradient_clip, DataParallel* parallel) {
  optimizer.zero_grad();
  StageLosses losses = stage_losses(model, batch, stage);
  losses.total.backward();
  const std::vector<torch::Tensor> parameters = stage_parameters(model, stage);
  if (parallel != nullptr) parallel->average_gradients(parameters);
  torch::nn::utils::clip_grad_norm_(parameters, gradient_clip);
  optimizer.step();
  return losses;
}

}  // namespace skinpose
