#pragma once
/// \file sparse_softmax.h
/// Sparse-Softmax (eqs. 5–6): softmax over each row's K largest entries, exactly zero
/// elsewhere, so its gradient outside the top K is zero.

#include <ATen/Tensor.h>

namespace skinpose {

/// confidences [..., J] → weights [..., J], each row non-negative with K non-zeros summing
/// to 1 − O(ε). W_ij = σ_ij e^{A_ij} / (Σ_j σ_ij e^{A_ij} + ε), σ_ij = [A_ij ≥ q_i], q_i the
/// row's K-th largest value. Computed stably (the row maximum is subtracted first, which
/// changes eq. 5 only in where ε applies).
at::Tensor sparse_softmax(const at::Tensor& confidences, int k, double epsilon = 1e-10);

/// The same softmax over the entries at `indices` [..., K] instead of the row's K largest:
/// the GT-index variant (the paper's Table 3) passes the ground truth's top K.
at::Tensor sparse_softmax_at(const at::Tensor& confidences, const at::Tensor& indices, double epsilon = 1e-10);

}  // namespace skinpose
