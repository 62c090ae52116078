#include "skinpose/forward/feature_knn.h"

#include <algorithm>

#include "skinpose/forward/blas_gemm.h"
#include "skinpose/forward/dense_layer.h"

namespace skinpose {

void minus_squared_norms(const float* rows_data, std::int64_t rows, std::int64_t columns, float* out) {
  for (std::int64_t r = 0; r < rows; ++r) {
    float sum = 0.0f;
    for (std::int64_t c = 0; c < columns; ++c) sum += rows_data[r * columns + c] * rows_data[r * columns + c];
    out[r] = -sum;
  }
}

NeighbourLists nearest_features(const FeatureMatrix& features, int k) {
  const Eigen::Index count = features.rows(), channels = features.cols();
  const Eigen::Index neighbours = std::min<Eigen::Index>(k, count);
  NeighbourLists out(count, neighbours);
  // 2 x_i·x_j − ‖x_j‖²: larger is nearer (‖x_i‖² is constant along a row). The same GEMM call
  // as nn/knn.cpp's addmm: C = −‖x_j‖² per row, then C += 2·X_block·Xᵀ.
  Eigen::RowVectorXf minus_squared(count);
  minus_squared_norms(features.data(), count, channels, minus_squared.data());
  const FeatureMatrix transposed = features.transpose();
  for_row_blocks(count, [&](Eigen::Index start, Eigen::Index rows) {
    FeatureMatrix closeness(rows, count);
    closeness.rowwise() = minus_squared;
    gemm_row_major(/*transpose_b=*/false, static_cast<int>(rows), static_cast<int>(count), static_cast<int>(channels), 2.0f, features.row(start).data(),
                   static_cast<int>(channels), transposed.data(), static_cast<int>(count), 1.0f, closeness.data(), static_cast<int>(count));
    largest_per_row(closeness.data(), rows, count, neighbours, out.data() + start * neighbours);
  });
  return out;
}

}  // namespace skinpose
