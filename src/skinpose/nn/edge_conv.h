#pragma once
/// \file edge_conv.h
/// EdgeConv with max aggregation over given neighbour lists (eqs. 2, 3, 11):
///   x'_i = max_{j ∈ N(i)} σ(W·[x_i, x_j − x_i] + b)
/// With one linear layer and a monotone activation σ (LeakyReLU), the max commutes with σ
/// and with the x_i term, and W·[x_i, x_j − x_i] = (W_a − W_b)·x_i + W_b·x_j, so
///   x'_i = σ((W_a − W_b)·x_i + b + max_j W_b·x_j):
/// each point is projected once and only the projections are gathered — the same function
/// as the per-edge MLP (forward_reference) at a fraction of the cost. The module keeps
/// W_a − W_b (`center`) and W_b (`neighbor`) as its parameters.

#include <torch/nn/module.h>
#include <torch/nn/modules/linear.h>

namespace skinpose {

class EdgeConvImpl : public torch::nn::Module {
 public:
  EdgeConvImpl(int in_channels, int out_channels);

  /// features [B,V,C_in], neighbors [B,V,K] int64 indices into V → [B,V,C_out]
  torch::Tensor forward(const torch::Tensor& features, const torch::Tensor& neighbors);
  /// The textbook formulation: builds every edge feature [B,V,K,2·C_in], applies the
  /// linear layer per edge, then the max. Same result; for tests and the benchmark.
  torch::Tensor forward_reference(const torch::Tensor& features, const torch::Tensor& neighbors);

  torch::nn::Linear center{nullptr};
  torch::nn::Linear neighbor{nullptr};
};
TORCH_MODULE(EdgeConv);

/// rows of `values` [B,V,C] picked by `indices` [B,V,K] → [B,V,K,C]
torch::Tensor gather_neighbors(const torch::Tensor& values, const torch::Tensor& indices);

/// LeakyReLU with slope 0.2, the activation of every layer here.
torch::Tensor leaky(const torch::Tensor& x);

}  // namespace skinpose
