#pragma once
/// \file skinning_pool.h
/// Skinning-based pooling (eq. 10) and unpooling (eq. 13): vertex features ↔ joint features
/// through the skinning weights.

#include <ATen/Tensor.h>

namespace skinpose {

/// O_j = Σ_i W_ij F_i / Σ_i W_ij.   weights [B,V,J], features [B,V,C] → [B,J,C]
/// A joint no vertex is weighted to gets 0 (the denominator is clamped at 1e-8).
at::Tensor skinning_pool(const at::Tensor& weights, const at::Tensor& features);

/// T'_i = Σ_j W_ij T_j.   weights [B,V,J], joint_features [B,J,C] → [B,V,C]
at::Tensor skinning_unpool(const at::Tensor& weights, const at::Tensor& joint_features);

}  // namespace skinpose
