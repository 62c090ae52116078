#pragma once
/// \file transfer_net.h
/// The pose-transfer branch (§3.2): a shared 3-layer GKEdgeConv encoder on source and
/// reference (eqs. 8–9) → skinning pooling with each mesh's weights (eq. 10) → per joint
/// concat(O_s, O_r, C_s, C_r) (eq. 12) → Skeleton EdgeConv → latent transforms T [J,h_t] →
/// unpooling with the source's weights (eq. 13) → MLP decoder on concat(T', V_s) (eq. 14).
/// Ours: the decoder predicts the displacement of each source vertex (V_t = V_s + f_d),
/// the LBS-like form the paper motivates, which trains far faster than absolute positions.

#include <torch/nn/module.h>
#include <torch/nn/modules/container/modulelist.h>
#include <torch/nn/modules/linear.h>

#include "skinpose/forward/network_config.h"

namespace skinpose {

struct TransferInput {
  torch::Tensor source_vertices;    ///< [B,Vs,3] canonical frame
  torch::Tensor source_rings;       ///< [B,Vs,Rs] int64
  torch::Tensor source_weights;     ///< [B,Vs,J]
  torch::Tensor source_joints;      ///< [B,J,3]
  torch::Tensor reference_vertices; ///< [B,Vr,3]
  torch::Tensor reference_rings;    ///< [B,Vr,Rr]
  torch::Tensor reference_weights;  ///< [B,Vr,J]
  torch::Tensor reference_joints;   ///< [B,J,3]
  torch::Tensor source_knn;         ///< optional [B,Vs,k]: kNN of the source positions
  torch::Tensor reference_knn;      ///< optional [B,Vr,k]
};

class TransferNetImpl : public torch::nn::Module {
 public:
  explicit TransferNetImpl(const NetworkConfig& config);
  /// → target vertices [B,Vs,3], in the source's vertex order
  torch::Tensor forward(const TransferInput& input);

 private:
  NetworkConfig config_;
  torch::nn::ModuleList encoder_;
  torch::nn::ModuleList skeleton_;
  torch::nn::Linear decoder1_{nullptr}, decoder2_{nullptr}, decoder3_{nullptr};
};
TORCH_MODULE(TransferNet);

}  // namespace skinpose
