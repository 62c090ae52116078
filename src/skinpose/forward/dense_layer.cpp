#include "skinpose/forward/dense_layer.h"

#include <algorithm>

#include "skinpose/forward/blas_gemm.h"
#include "skinpose/util/parallel_for.h"
#include "skinpose/util/thread_count.h"

namespace skinpose {

namespace {
/// Rows per task: nn/knn.cpp's blocks, so that each block makes the same GEMM call.
constexpr Eigen::Index kRowBlock = 256;
}  // namespace

void for_row_blocks(Eigen::Index rows, const std::function<void(Eigen::Index start, Eigen::Index count)>& work) {
  const Eigen::Index blocks = (rows + kRowBlock - 1) / kRowBlock;
  const auto threads = static_cast<int>(std::min<Eigen::Index>(requested_thread_count(), blocks));
  const auto block = [&](long long b) { work(b * kRowBlock, std::min<Eigen::Index>(kRowBlock, rows - b * kRowBlock)); };
  if (threads <= 1) {
    for (Eigen::Index b = 0; b < blocks; ++b) block(b);
  } else {
    parallel_for(blocks, threads, block);
  }
}

FeatureMatrix DenseLayer::apply(const FeatureMatrix& x) const {
  // LibTorch's Linear call, whole: C = bias, then C += x·Wᵀ (β = 1); without bias, β = 0.
  // Splitting the rows, or BLAS's own threads, would change the rounding (blas_gemm.h).
  FeatureMatrix out(x.rows(), outputs());
  if (bias.size() > 0) out.rowwise() = bias;
  const float beta = bias.size() > 0 ? 1.0f : 0.0f;
  gemm_row_major(/*transpose_b=*/true, static_cast<int>(x.rows()), outputs(), inputs(), 1.0f, x.data(), inputs(), weight.data(), inputs(), beta, out.data(),
                 outputs());
  return out;
}

void leaky_in_place(FeatureMatrix& x) {
  // max(x, 0.2x) is x above 0 and 0.2x below: LeakyReLU, in packed instructions.
  x.array() = x.array().max(0.2f * x.array());
}

FeatureMatrix side_by_side(const FeatureMatrix& a, const FeatureMatrix& b) {
  FeatureMatrix out(a.rows(), a.cols() + b.cols());
  out << a, b;
  return out;
}

}  // namespace skinpose
