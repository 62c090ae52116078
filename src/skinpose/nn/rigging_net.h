#pragma once
/// \file rigging_net.h
/// The rigging branch (§3.1): skinning weights by 3 GKEdgeConv → global max-pool →
/// per-vertex MLP → confidences A → Sparse-Softmax (eqs. 4–6); joints by 3 more GKEdgeConv
/// → skinning pooling with W (eq. 10) → Skeleton EdgeConv (eq. 11) → C. Ours: the joint
/// branch also pools the vertex positions with W and predicts C as that weighted centroid
/// plus a learned offset, so an untrained network already starts near the body's parts.

#include <torch/nn/module.h>
#include <torch/nn/modules/container/modulelist.h>
#include <torch/nn/modules/linear.h>

#include "skinpose/nn/gk_edge_conv.h"
#include "skinpose/forward/network_config.h"
#include "skinpose/nn/skeleton_edge_conv.h"

namespace skinpose {

struct RigPrediction {
  torch::Tensor confidences;  ///< A [B,V,J]
  torch::Tensor weights;      ///< W [B,V,J], K non-zeros per row (softmax for N(S))
  torch::Tensor joints;       ///< C [B,J,3], in the input's frame
};

class RiggingNetImpl : public torch::nn::Module {
 public:
  explicit RiggingNetImpl(const NetworkConfig& config);
  /// vertices [B,V,3] (canonical frame, meters), rings [B,V,R] int64, and optionally the
  /// vertices' own kNN [B,V,k] (see position_knn). `support_weights` [B,V,J], in training
  /// only: Sparse-Softmax keeps these weights' top K instead of the confidences' (the
  /// GT-index variant, given the ground truth).
  RigPrediction forward(const torch::Tensor& vertices, const torch::Tensor& rings, const torch::Tensor& vertex_knn = {},
                        const torch::Tensor& support_weights = {});

 private:
  NetworkConfig config_;
  torch::nn::ModuleList weight_encoder_;
  torch::nn::Linear global_{nullptr};
  torch::nn::Linear head1_{nullptr}, head2_{nullptr}, head3_{nullptr};
  torch::nn::ModuleList joint_encoder_;
  torch::nn::ModuleList joint_skeleton_;
  torch::nn::Linear joint_offset_{nullptr};
};
TORCH_MODULE(RiggingNet);

/// Runs three GKEdgeConv layers and concatenates their outputs (DGCNN's skip links). The
/// first layer's kNN is that of the vertex positions: `vertex_knn` when given.
torch::Tensor encode_vertices(torch::nn::ModuleList& layers, const torch::Tensor& vertices, const torch::Tensor& rings,
                              const torch::Tensor& vertex_knn = {});

}  // namespace skinpose
