#include "skinpose/forward/network_input.h"

#include <algorithm>

#include "skinpose/forward/feature_knn.h"
#include "skinpose/mesh/topology.h"

namespace skinpose {

NeighbourLists padded_rings(const Vertices& vertices, const Triangles& triangles, int fallback_k) {
  const auto count = static_cast<int>(vertices.rows());
  const VertexRings rings = vertex_rings(count, triangles);
  int width = 1;
  bool needs_fallback = false;
  for (int v = 0; v < count; ++v) {
    width = std::max(width, rings.degree(v));
    needs_fallback = needs_fallback || rings.degree(v) == 0;
  }
  NeighbourLists nearest;
  if (needs_fallback) {
    nearest = nearest_features(FeatureMatrix(vertices), fallback_k + 1);  // includes the point itself
    width = std::max<int>(width, static_cast<int>(nearest.cols()) - 1);
  }
  NeighbourLists out(count, width);
  for (int v = 0; v < count; ++v) {
    const int degree = rings.degree(v);
    for (int k = 0; k < width; ++k) {
      if (degree > 0) {
        out(v, k) = rings.neighbors[static_cast<std::size_t>(rings.offsets[static_cast<std::size_t>(v)] + (k < degree ? k : 0))];
      } else {
        const Eigen::Index available = nearest.cols() - 1;
        out(v, k) = available > 0 ? nearest(v, 1 + std::min<Eigen::Index>(k, available - 1)) : v;
      }
    }
  }
  return out;
}

NetworkInput network_input(const Vertices& vertices, const Triangles& triangles, int knn) {
  NetworkInput input;
  input.vertices = vertices;
  input.rings = padded_rings(vertices, triangles);
  input.knn = nearest_features(input.vertices, knn);
  return input;
}

}  // namespace skinpose
