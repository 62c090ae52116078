#include "skinpose/nn/skeleton_edge_conv.h"

namespace skinpose {

torch::Tensor skeleton_neighbors(const std::vector<int>& parents) {
  const auto joints = static_cast<int64_t>(parents.size());
  std::vector<std::vector<int64_t>> lists(parents.size());
  for (int64_t j = 0; j < joints; ++j) {
    if (parents[j] >= 0) {
      lists[j].push_back(parents[j]);
      lists[parents[j]].push_back(j);
    }
  }
  std::size_t width = 1;
  for (const auto& list : lists) width = std::max(width, list.size());
  torch::Tensor neighbors = torch::empty({joints, static_cast<int64_t>(width)}, torch::kLong);
  auto access = neighbors.accessor<int64_t, 2>();
  for (int64_t j = 0; j < joints; ++j) {
    for (std::size_t k = 0; k < width; ++k) access[j][static_cast<int64_t>(k)] = lists[j].empty() ? j : lists[j][std::min(k, lists[j].size() - 1)];
  }
  return neighbors;
}

SkeletonEdgeConvImpl::SkeletonEdgeConvImpl(int in_channels, int out_channels, const std::vector<int>& parents) {
  conv_ = register_module("conv", EdgeConv(in_channels, out_channels));
  neighbors_ = register_buffer("neighbors", skeleton_neighbors(parents));
}

torch::Tensor SkeletonEdgeConvImpl::forward(const torch::Tensor& joint_features) {
  const torch::Tensor neighbors = neighbors_.unsqueeze(0).expand({joint_features.size(0), -1, -1});
  return conv_->forward(joint_features, neighbors);
}

}  // namespace skinpose
