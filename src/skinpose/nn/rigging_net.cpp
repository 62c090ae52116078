#include "skinpose/nn/rigging_net.h"

#include <numeric>

#include "skinpose/nn/knn.h"
#include "skinpose/nn/skinning_pool.h"
#include "skinpose/nn/sparse_softmax.h"

namespace skinpose {

torch::Tensor encode_vertices(torch::nn::ModuleList& layers, const torch::Tensor& vertices, const torch::Tensor& rings,
                              const torch::Tensor& vertex_knn) {
  std::vector<torch::Tensor> outputs;
  torch::Tensor x = vertices;
  for (const auto& layer : *layers) {
    x = layer->as<GKEdgeConv>()->forward(x, rings, outputs.empty() ? vertex_knn : torch::Tensor());
    outputs.push_back(x);
  }
  return torch::cat(outputs, -1);
}

RiggingNetImpl::RiggingNetImpl(const NetworkConfig& config) : config_(config) {
  const int joints = config.joint_count();
  weight_encoder_ = register_module("weight_encoder", torch::nn::ModuleList());
  joint_encoder_ = register_module("joint_encoder", torch::nn::ModuleList());
  int in = 3;
  for (const int width : config.rig_widths) {
    weight_encoder_->push_back(GKEdgeConv(in, width, config.knn));
    joint_encoder_->push_back(GKEdgeConv(in, width, config.knn));
    in = width;
  }
  const int local = std::accumulate(config.rig_widths.begin(), config.rig_widths.end(), 0);
  global_ = register_module("shape_feature", torch::nn::Linear(local, config.rig_global_width));
  head1_ = register_module("head1", torch::nn::Linear(local + config.rig_global_width, config.rig_head_width));
  head2_ = register_module("head2", torch::nn::Linear(config.rig_head_width, config.rig_head_width));
  head3_ = register_module("head3", torch::nn::Linear(config.rig_head_width, joints));
  joint_skeleton_ = register_module("joint_skeleton", torch::nn::ModuleList());
  in = local + 3;
  for (const int width : config.joint_skeleton_widths) {
    joint_skeleton_->push_back(SkeletonEdgeConv(in, width, config.skeleton.joint_parents()));
    in = width;
  }
  joint_offset_ = register_module("joint_offset", torch::nn::Linear(in, 3));
}

RigPrediction RiggingNetImpl::forward(const torch::Tensor& vertices, const torch::Tensor& rings, const torch::Tensor& vertex_knn,
                                      const torch::Tensor& support_weights) {
  RigPrediction out;
  // Both encoders start from the same positions: their first kNN is shared.
  const torch::Tensor knn = vertex_knn.defined() ? vertex_knn : knn_indices(vertices, config_.knn);
  const torch::Tensor local = encode_vertices(weight_encoder_, vertices, rings, knn);  // [B,V,Σw]
  const torch::Tensor global = std::get<0>(leaky(global_->forward(local)).max(1, /*keepdim=*/true));
  const torch::Tensor both = torch::cat({local, global.expand({-1, local.size(1), -1})}, -1);
  out.confidences = head3_->forward(leaky(head2_->forward(leaky(head1_->forward(both)))));  // eq. (4)
  if (config_.ablation.plain_softmax) {
    out.weights = torch::softmax(out.confidences, -1);
  } else if (support_weights.defined()) {
    out.weights = sparse_softmax_at(out.confidences, std::get<1>(support_weights.topk(config_.sparse_top_k, /*dim=*/-1)));
  } else {
    out.weights = sparse_softmax(out.confidences, config_.sparse_top_k);
  }

  const torch::Tensor features = encode_vertices(joint_encoder_, vertices, rings, knn);
  const torch::Tensor centroids = skinning_pool(out.weights, vertices);  // [B,J,3]
  torch::Tensor x = torch::cat({skinning_pool(out.weights, features), centroids}, -1);  // eq. (10)
  for (const auto& layer : *joint_skeleton_) x = layer->as<SkeletonEdgeConv>()->forward(x);  // eq. (11)
  out.joints = centroids + joint_offset_->forward(x);
  return out;
}

}  // namespace skinpose
