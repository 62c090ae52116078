#pragma once
/// \file dense_layer.h
/// A fully connected layer and the activation of every layer, without LibTorch.

#include <functional>

#include "skinpose/forward/feature_matrix.h"

namespace skinpose {

/// y = x·Wᵀ + b, as torch::nn::Linear stores it.
struct DenseLayer {
  FeatureMatrix weight;   ///< [out, in]
  Eigen::RowVectorXf bias;  ///< [out]; empty for a layer without bias

  int inputs() const { return static_cast<int>(weight.cols()); }
  int outputs() const { return static_cast<int>(weight.rows()); }
  /// x [N, in] → [N, out]
  FeatureMatrix apply(const FeatureMatrix& x) const;
};

/// Runs `work(start, count)` over blocks of 256 rows on the requested threads. BLAS itself
/// runs single-threaded, as LibTorch's does here (runtime/threads.cpp): its threads would
/// change the rounding.
void for_row_blocks(Eigen::Index rows, const std::function<void(Eigen::Index start, Eigen::Index count)>& work);

/// LeakyReLU with slope 0.2 (nn/edge_conv.h's `leaky`), in place.
void leaky_in_place(FeatureMatrix& x);

/// [a, b] side by side.   a [N, A], b [N, B] → [N, A+B]
FeatureMatrix side_by_side(const FeatureMatrix& a, const FeatureMatrix& b);

}  // namespace skinpose
