#include "skinpose/nn/gk_edge_conv.h"

#include "skinpose/nn/knn.h"

namespace skinpose {

GKEdgeConvImpl::GKEdgeConvImpl(int in_channels, int out_channels, int k) : k_(k) {
  dynamic_ = register_module("dynamic", EdgeConv(in_channels, out_channels));
  ring_ = register_module("ring", EdgeConv(in_channels, out_channels));
  mix_ = register_module("mix", torch::nn::Linear(2 * out_channels, out_channels));
}

torch::Tensor GKEdgeConvImpl::forward(const torch::Tensor& features, const torch::Tensor& rings, const torch::Tensor& knn) {
  const torch::Tensor neighbours = knn.defined() ? knn : knn_indices(features, k_);  // rebuilt from this layer's input
  return leaky(mix_->forward(torch::cat({dynamic_->forward(features, neighbours), ring_->forward(features, rings)}, -1)));
}

torch::Tensor GKEdgeConvImpl::forward_reference(const torch::Tensor& features, const torch::Tensor& rings) {
  const torch::Tensor knn = knn_indices_reference(features, k_);
  return leaky(mix_->forward(torch::cat({dynamic_->forward_reference(features, knn), ring_->forward_reference(features, rings)}, -1)));
}

}  // namespace skinpose
