#pragma once
/// \file skinning_layers.h
/// The layers that work through skinning weights, without LibTorch: Sparse-Softmax (eqs.
/// 5–6) and skinning pooling (eq. 10) and unpooling (eq. 13), as in nn/sparse_softmax.h and
/// nn/skinning_pool.h.

#include "skinpose/forward/feature_matrix.h"

namespace skinpose {

/// Each row's K largest confidences through a softmax, the rest 0.   confidences [V,J] → [V,J]
FeatureMatrix sparse_softmax(const FeatureMatrix& confidences, int k, float epsilon = 1e-10f);

/// A plain softmax per row (the N(S) ablation).
FeatureMatrix row_softmax(const FeatureMatrix& confidences);

/// O_j = Σ_i W_ij F_i / Σ_i W_ij, 0 for a joint no vertex weights (clamped at 1e-8).
///   weights [V,J], features [V,C] → [J,C]
FeatureMatrix skinning_pool(const FeatureMatrix& weights, const FeatureMatrix& features);

/// T'_i = Σ_j W_ij T_j.   weights [V,J], joint_features [J,C] → [V,C]
FeatureMatrix skinning_unpool(const FeatureMatrix& weights, const FeatureMatrix& joint_features);

}  // namespace skinpose
