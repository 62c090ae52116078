#include "skinpose/nn/edge_conv.h"

#include "skinpose/nn/gather_max.h"

#include <torch/nn/functional/activation.h>

namespace skinpose {

torch::Tensor leaky(const torch::Tensor& x) { return torch::leaky_relu(x, 0.2); }

torch::Tensor gather_neighbors(const torch::Tensor& values, const torch::Tensor& indices) {
  const int64_t batch = values.size(0), count = values.size(1), channels = values.size(2);
  const int64_t points = indices.size(1), k = indices.size(2);
  // One flat index_select over the batch: offset each sample's indices by b·V.
  const torch::Tensor offsets = torch::arange(batch, indices.options()).view({batch, 1, 1}) * count;
  const torch::Tensor flat = (indices + offsets).reshape({-1});
  return values.reshape({batch * count, channels}).index_select(0, flat).view({batch, points, k, channels});
}

EdgeConvImpl::EdgeConvImpl(int in_channels, int out_channels) {
  center = register_module("center", torch::nn::Linear(torch::nn::LinearOptions(in_channels, out_channels)));
  neighbor = register_module("neighbor", torch::nn::Linear(torch::nn::LinearOptions(in_channels, out_channels).bias(false)));
}

torch::Tensor EdgeConvImpl::forward(const torch::Tensor& features, const torch::Tensor& neighbors) {
  const torch::Tensor projected = neighbor->forward(features);                              // W_b·x_j, once per point
  const torch::Tensor nearest = gather_max(projected, neighbors);                           // max over j, fused
  return leaky(center->forward(features) + nearest);
}

torch::Tensor EdgeConvImpl::forward_reference(const torch::Tensor& features, const torch::Tensor& neighbors) {
  const torch::Tensor x_j = gather_neighbors(features, neighbors);         // [B,V,K,C]
  const torch::Tensor x_i = features.unsqueeze(2).expand_as(x_j);
  const torch::Tensor edges = torch::cat({x_i, x_j - x_i}, -1);             // [B,V,K,2C]
  const torch::Tensor weight = torch::cat({center->weight + neighbor->weight, neighbor->weight}, 1);  // [W_a, W_b]
  const torch::Tensor per_edge = leaky(torch::matmul(edges, weight.t()) + center->bias);
  return std::get<0>(per_edge.max(2));
}

}  // namespace skinpose
