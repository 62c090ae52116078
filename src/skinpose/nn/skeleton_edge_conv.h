#pragma once
/// \file skeleton_edge_conv.h
/// Skeleton EdgeConv (eq. 11): EdgeConv over the fixed skeleton tree, N(i) = i's parent and
/// children.

#include <vector>

#include <torch/nn/module.h>

#include "skinpose/nn/edge_conv.h"

namespace skinpose {

/// forward/edge_conv_layer.h's skeleton_neighbour_lists as a tensor [J,K] int64.
torch::Tensor skeleton_neighbors(const std::vector<int>& parents);

class SkeletonEdgeConvImpl : public torch::nn::Module {
 public:
  SkeletonEdgeConvImpl(int in_channels, int out_channels, const std::vector<int>& parents);
  /// joint_features [B,J,C_in] → [B,J,C_out]
  torch::Tensor forward(const torch::Tensor& joint_features);

 private:
  EdgeConv conv_{nullptr};
  torch::Tensor neighbors_;  // [J,K], a buffer (moves with the module's device)
};
TORCH_MODULE(SkeletonEdgeConv);

}  // namespace skinpose
