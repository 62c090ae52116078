#include "skinpose/forward/edge_conv_layer.h"

#include <algorithm>

#include "skinpose/forward/feature_knn.h"

namespace skinpose {

FeatureMatrix gather_max(const FeatureMatrix& values, const NeighbourLists& neighbours) {
  const Eigen::Index channels = values.cols(), k = neighbours.cols();
  FeatureMatrix out(neighbours.rows(), channels);
  for (Eigen::Index row = 0; row < neighbours.rows(); ++row) {
    float* best = out.row(row).data();
    const float* first = values.row(neighbours(row, 0)).data();
    std::copy(first, first + channels, best);
    for (Eigen::Index n = 1; n < k; ++n) {
      const float* candidate = values.row(neighbours(row, n)).data();
      for (Eigen::Index c = 0; c < channels; ++c) best[c] = std::max(best[c], candidate[c]);
    }
  }
  return out;
}

FeatureMatrix EdgeConvLayer::apply(const FeatureMatrix& features, const NeighbourLists& neighbours) const {
  FeatureMatrix out = center.apply(features);
  out += gather_max(neighbor.apply(features), neighbours);
  leaky_in_place(out);
  return out;
}

FeatureMatrix GKEdgeConvLayer::apply(const FeatureMatrix& features, const NeighbourLists& rings, const NeighbourLists& knn) const {
  const NeighbourLists neighbours = knn.size() > 0 ? knn : nearest_features(features, k);
  FeatureMatrix out = mix.apply(side_by_side(dynamic.apply(features, neighbours), ring.apply(features, rings)));
  leaky_in_place(out);
  return out;
}

NeighbourLists skeleton_neighbour_lists(const std::vector<int>& parents) {
  const auto joints = static_cast<Eigen::Index>(parents.size());
  std::vector<std::vector<int>> lists(parents.size());
  for (std::size_t j = 0; j < parents.size(); ++j) {
    if (parents[j] >= 0) {
      lists[j].push_back(parents[j]);
      lists[static_cast<std::size_t>(parents[j])].push_back(static_cast<int>(j));
    }
  }
  std::size_t width = 1;
  for (const auto& list : lists) width = std::max(width, list.size());
  NeighbourLists out(joints, static_cast<Eigen::Index>(width));
  for (Eigen::Index j = 0; j < joints; ++j) {
    const auto& list = lists[static_cast<std::size_t>(j)];
    for (std::size_t k = 0; k < width; ++k) out(j, static_cast<Eigen::Index>(k)) = list.empty() ? static_cast<int>(j) : list[std::min(k, list.size() - 1)];
  }
  return out;
}

FeatureMatrix encode_vertices(const std::vector<GKEdgeConvLayer>& layers, const FeatureMatrix& vertices, const NeighbourLists& rings,
                              const NeighbourLists& vertex_knn) {
  std::vector<FeatureMatrix> outputs;
  Eigen::Index width = 0;
  for (const GKEdgeConvLayer& layer : layers) {
    outputs.push_back(layer.apply(outputs.empty() ? vertices : outputs.back(), rings, outputs.empty() ? vertex_knn : NeighbourLists()));
    width += outputs.back().cols();
  }
  FeatureMatrix out(vertices.rows(), width);
  Eigen::Index at = 0;
  for (const FeatureMatrix& output : outputs) {
    out.middleCols(at, output.cols()) = output;
    at += output.cols();
  }
  return out;
}

}  // namespace skinpose
