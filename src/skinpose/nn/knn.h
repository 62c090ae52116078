#pragma once
/// \file knn.h
/// k nearest neighbours in feature space, one matmul and one top-k per batch.

#include <ATen/Tensor.h>

namespace skinpose {

/// features [B,V,C] → indices [B,V,k] int64 of each point's k nearest points (itself
/// included, at distance 0), by squared Euclidean distance ‖x_i‖² + ‖x_j‖² − 2 x_i·x_j.
/// No gradient flows through the choice.
at::Tensor knn_indices(const at::Tensor& features, int k);

}  // namespace skinpose
