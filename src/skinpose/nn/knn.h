#pragma once
/// \file knn.h
/// k nearest neighbours in feature space: one matmul per row block, then a per-row selection.

#include <ATen/Tensor.h>

namespace skinpose {

/// features [B,V,C] → indices [B,V,k] int64 of each point's k nearest points (itself
/// included, at distance 0), nearest first, by squared Euclidean distance
/// ‖x_i‖² + ‖x_j‖² − 2 x_i·x_j. No gradient flows through the choice. Float CPU tensors take
/// the fast path; others (a GPU's, doubles) the reference below.
at::Tensor knn_indices(const at::Tensor& features, int k);

/// The same by the textbook formulation (the whole [B,V,V] distance tensor, then at::topk),
/// for tests and for the reference layers the benchmark compares against.
at::Tensor knn_indices_reference(const at::Tensor& features, int k);

}  // namespace skinpose
