#pragma once
/// \file gk_edge_conv.h
/// GKEdgeConv (eqs. 1–3): an EdgeConv over the dynamic kNN of the input features and one
/// over the static mesh 1-ring, concatenated and mixed by a linear layer.

#include <torch/nn/module.h>
#include <torch/nn/modules/linear.h>

#include "skinpose/nn/edge_conv.h"

namespace skinpose {

class GKEdgeConvImpl : public torch::nn::Module {
 public:
  GKEdgeConvImpl(int in_channels, int out_channels, int k);

  /// features [B,V,C_in], rings [B,V,R] int64 (padded 1-rings) → [B,V,C_out]
  /// `knn` [B,V,k]: the kNN of `features` when the caller already has it (an undefined
  /// tensor: computed here).
  torch::Tensor forward(const torch::Tensor& features, const torch::Tensor& rings, const torch::Tensor& knn = {});
  /// The same with textbook EdgeConvs (per-edge features): tests and benchmark.
  torch::Tensor forward_reference(const torch::Tensor& features, const torch::Tensor& rings);

 private:
  int k_;
  EdgeConv dynamic_{nullptr};  // eq. (2), w_k
  EdgeConv ring_{nullptr};     // eq. (3), w_g
  torch::nn::Linear mix_{nullptr};  // eq. (1), w_gk
};
TORCH_MODULE(GKEdgeConv);

}  // namespace skinpose
