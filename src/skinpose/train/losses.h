#pragma once
/// \file losses.h
/// The training losses, eqs. (15)–(20).

#include <ATen/Tensor.h>

namespace skinpose {

/// eq. (17): −1/(n·m) Σ_i Σ_{j ∈ topk(W_i)} Ŵ_ij log(W_ij / (Ŵ_ij + ε)), the KL divergence over
/// each vertex's k largest predicted weights. With `cross_entropy` (the N(K) ablation):
/// −1/(n·m) Σ_i Σ_j Ŵ_ij log(W_ij + ε) over all joints.
///   predicted, truth [B,V,J]
at::Tensor skinning_weight_loss(const at::Tensor& predicted, const at::Tensor& truth, int k, bool cross_entropy = false,
                                double epsilon = 1e-10);

/// Ours, added to eq. (17) in training: KL(Ŵ_i ‖ softmax(C_i)) over all joints, with eq. (17)'s
/// 1/(n·m). Sparse-Softmax passes no gradient outside the predicted top-k, so eq. (17) alone
/// never raises a true joint that starts outside it; the dense softmax of the same confidences
/// does, and its top-k renormalised is exactly the Sparse-Softmax output.   confidences, truth [B,V,J]
at::Tensor weight_support_loss(const at::Tensor& confidences, const at::Tensor& truth, double epsilon = 1e-10);

/// eq. (18): mean over joints of ‖C − Ĉ‖².   [B,J,3]
at::Tensor joint_loss(const at::Tensor& predicted, const at::Tensor& truth);

/// eq. (19): mean over vertices of ‖V − V̂‖².   [B,V,3]
at::Tensor vertex_loss(const at::Tensor& predicted, const at::Tensor& truth);

/// eq. (20): mean over edges of (|e| − |ê|)².   vertices [B,V,3], edges [B,E,2] int64
at::Tensor edge_length_loss(const at::Tensor& predicted, const at::Tensor& truth, const at::Tensor& edges);

}  // namespace skinpose
