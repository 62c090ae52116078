#include "skinpose/train/training_step.h"

#include <fmt/format.h>
#include <torch/nn/utils/clip_grad.h>

#include "skinpose/nn/mesh_topology.h"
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
  // Source and reference have the same resolution in training: one rigging pass for both.
  auto rig_both = [&] {
    const torch::Tensor vertices = torch::cat({batch.input.source_vertices, batch.input.reference_vertices});
    const torch::Tensor rings = concat_rings(batch.input.source_rings, batch.input.reference_rings);
    const torch::Tensor support = stage.ground_truth_top_k && stage.train_rigging ? torch::cat({batch.source_weights, batch.reference_weights}) : torch::Tensor();
    return model->rigging->forward(vertices, rings, torch::cat({batch.input.source_knn, batch.input.reference_knn}), support);
  };
  RigPrediction rig;
  if (stage.train_rigging) {
    rig = rig_both();
  } else {
    const torch::NoGradGuard frozen;
    rig = rig_both();
  }
  if (stage.alpha > 0 || stage.beta > 0) {
    const torch::Tensor truth_weights = torch::cat({batch.source_weights, batch.reference_weights});
    const torch::Tensor truth_joints = torch::cat({batch.source_joints, batch.reference_joints});
    losses.weights = skinning_weight_loss(rig.weights, truth_weights, config.sparse_top_k, config.ablation.cross_entropy);  // eq. (17)
    if (stage.weight_support) losses.weights = losses.weights + weight_support_loss(rig.confidences, truth_weights);
    losses.joints = joint_loss(rig.joints, truth_joints);                                                                 // eq. (18)
  }
  if (stage.gamma > 0 || stage.delta > 0) {
    const int b = batch.size();
    TransferInput input = batch.input;
    input.source_weights = rig.weights.narrow(0, 0, b);
    input.reference_weights = rig.weights.narrow(0, b, b);
    input.source_joints = rig.joints.narrow(0, 0, b);
    input.reference_joints = rig.joints.narrow(0, b, b);
    const torch::Tensor predicted = model->transfer->forward(input);
    losses.vertices = vertex_loss(predicted, batch.target);                         // eq. (19)
    losses.edges = edge_length_loss(predicted, batch.target, batch.source_edges);  // eq. (20)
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
