#pragma once
/// \file gather_max.h
/// max_{k} values[b, neighbors[b,i,k], :] as one fused CPU kernel with its own backward:
/// the textbook gather → max materialises a [B,V,K,C] tensor forward and another backward
/// (≈130 MB per layer at V = 2000, K = 16, C = 128); this reads the neighbours in place and
/// routes each output's gradient straight to the row that won the max.

#include <ATen/Tensor.h>

namespace skinpose {

/// values [B,V,C] float, neighbors [B,W,K] int64 (indices into V) → [B,W,C]. Differentiable
/// in `values`. Non-CPU tensors fall back to gather + max.
at::Tensor gather_max(const at::Tensor& values, const at::Tensor& neighbors);

}  // namespace skinpose
