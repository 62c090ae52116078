#include "skinpose/nn/skeleton_edge_conv.h"

#include "skinpose/forward/edge_conv_layer.h"
#include "skinpose/nn/mesh_topology.h"

namespace skinpose {

torch::Tensor skeleton_neighbors(const std::vector<int>& parents) { return neighbour_tensor(skeleton_neighbour_lists(parents)); }

SkeletonEdgeConvImpl::SkeletonEdgeConvImpl(int in_channels, int out_channels, const std::vector<int>& parents) {
  conv_ = register_module("conv", EdgeConv(in_channels, out_channels));
  neighbors_ = register_buffer("neighbors", skeleton_neighbors(parents));
}

torch::Tensor SkeletonEdgeConvImpl::forward(const torch::Tensor& joint_features) {
  const torch::Tensor neighbors = neighbors_.unsqueeze(0).expand({joint_features.size(0), -1, -1});
  return conv_->forward(joint_features, neighbors);
}

}  // namespace skinpose
