#pragma once
/// \file feature_knn.h
/// k nearest neighbours in feature space without LibTorch, computed as nn/knn.h computes
/// them (the same closeness, the same selection), so both passes pick the same neighbours.

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include "skinpose/forward/feature_matrix.h"

namespace skinpose {

/// features [V,C] → [V,min(k,V)] each point's nearest points (itself included, at distance
/// 0), nearest first, by squared Euclidean distance; among equals the earlier index first.
NeighbourLists nearest_features(const FeatureMatrix& features, int k);

/// −‖x_j‖² of each of `rows` rows of `columns` floats, summed in order: nn/knn.cpp uses the
/// same, so both kNNs compute the same closeness bit for bit.
void minus_squared_norms(const float* rows_data, std::int64_t rows, std::int64_t columns, float* out);

/// The indices of the k largest entries of each of `rows` rows of `columns` values, largest
/// first, earlier index first among equals, into out [rows, k]. An insertion buffer of k:
/// almost every entry fails the first comparison, which is why this is ~4× faster than
/// at::topk's general selection at k = 16, V = 1000. Shared with nn/knn.cpp.
template <typename Index>
void largest_per_row(const float* rows_data, std::int64_t rows, std::int64_t columns, std::int64_t k, Index* out) {
  constexpr std::int64_t kChunk = 16;  // a chunk whose largest value cannot enter is skipped whole
  std::vector<float> values(static_cast<std::size_t>(k));
  std::vector<Index> indices(static_cast<std::size_t>(k));
  for (std::int64_t r = 0; r < rows; ++r) {
    const float* row = rows_data + r * columns;
    std::int64_t filled = 0;
    const auto offer = [&](std::int64_t j) {
      const float value = row[j];
      if (filled == k && !(value > values[static_cast<std::size_t>(k - 1)])) return;
      std::int64_t slot = filled < k ? filled++ : k - 1;
      for (; slot > 0 && values[static_cast<std::size_t>(slot - 1)] < value; --slot) {
        values[static_cast<std::size_t>(slot)] = values[static_cast<std::size_t>(slot - 1)];
        indices[static_cast<std::size_t>(slot)] = indices[static_cast<std::size_t>(slot - 1)];
      }
      values[static_cast<std::size_t>(slot)] = value;
      indices[static_cast<std::size_t>(slot)] = static_cast<Index>(j);
    };
    std::int64_t j = 0;
    for (; j + kChunk <= columns; j += kChunk) {
      if (filled == k) {
        float largest = -std::numeric_limits<float>::infinity();
        for (std::int64_t c = 0; c < kChunk; ++c) largest = std::max(largest, row[j + c]);  // vectorises
        if (!(largest > values[static_cast<std::size_t>(k - 1)])) continue;
      }
      for (std::int64_t c = 0; c < kChunk; ++c) offer(j + c);
    }
    for (; j < columns; ++j) offer(j);
    for (std::int64_t i = 0; i < k; ++i) out[r * k + i] = indices[static_cast<std::size_t>(i)];
  }
}

}  // namespace skinpose
