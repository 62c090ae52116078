#pragma once
/// \file training_batch.h
/// Generated pairs as network tensors: every mesh centred on its bounding box (the
/// canonical frame; metrics compare bbox-centred meshes), ground-truth joints in the frame
/// of their own mesh, dense ground-truth weights, 1-rings and the source's edges.

#include <vector>

#include <torch/types.h>

#include "skinpose/data/pair_generator.h"
#include "skinpose/nn/transfer_net.h"

namespace skinpose {

struct TrainingBatch {
  TransferInput input;            ///< weights and joints are the ground truth here
  torch::Tensor target;           ///< [B,V,3] bbox-centred target
  torch::Tensor source_edges;     ///< [B,E,2]
  torch::Tensor source_weights;   ///< [B,V,J] ground truth (also in input)
  torch::Tensor reference_weights;
  torch::Tensor source_joints;    ///< [B,J,3] ground truth
  torch::Tensor reference_joints;

  int size() const { return static_cast<int>(target.size(0)); }
  TrainingBatch to(const torch::Device& device) const;
};

/// All pairs must share source and reference vertex counts (one body model does). `knn`:
/// the network's k, for the positions' precomputed kNN.
TrainingBatch make_training_batch(const std::vector<TrainingPair>& pairs, int joint_count, int knn);

}  // namespace skinpose
