#pragma once
/// \file edge_conv_layer.h
/// The EdgeConv family without LibTorch, in the projected form of nn/edge_conv.h:
///   x'_i = σ((W_a − W_b)·x_i + b + max_j W_b·x_j)
/// EdgeConv (eqs. 2, 3, 11), GKEdgeConv (eq. 1: a kNN EdgeConv and a 1-ring EdgeConv mixed by
/// a linear layer) and Skeleton EdgeConv (the joints' tree as the neighbourhood).

#include <vector>

#include "skinpose/forward/dense_layer.h"

namespace skinpose {

/// out_i = max over the rows of `values` that `neighbours` lists for i.
///   values [N,C], neighbours [P,K] → [P,C]
FeatureMatrix gather_max(const FeatureMatrix& values, const NeighbourLists& neighbours);

struct EdgeConvLayer {
  DenseLayer center;    ///< W_a − W_b, with the bias
  DenseLayer neighbor;  ///< W_b, no bias
  /// features [N,C_in], neighbours [N,K] → [N,C_out]
  FeatureMatrix apply(const FeatureMatrix& features, const NeighbourLists& neighbours) const;
};

struct GKEdgeConvLayer {
  EdgeConvLayer dynamic;  ///< eq. (2), over the kNN of the layer's input
  EdgeConvLayer ring;     ///< eq. (3), over the mesh 1-ring
  DenseLayer mix;         ///< eq. (1)
  int k = 16;
  /// features [V,C_in], rings [V,R]; `knn` [V,k]: the kNN of `features` when the caller has
  /// it (empty: computed here) → [V,C_out]
  FeatureMatrix apply(const FeatureMatrix& features, const NeighbourLists& rings, const NeighbourLists& knn = {}) const;
};

/// Each joint's neighbours: its parent and children, padded by repeating the last (a joint
/// alone lists itself).   parents [J] → [J, widest]
NeighbourLists skeleton_neighbour_lists(const std::vector<int>& parents);

struct SkeletonEdgeConvLayer {
  EdgeConvLayer conv;
  NeighbourLists neighbours;  ///< skeleton_neighbour_lists of the model's skeleton
  /// joint features [J,C_in] → [J,C_out]
  FeatureMatrix apply(const FeatureMatrix& joint_features) const { return conv.apply(joint_features, neighbours); }
};

/// Three GKEdgeConv layers, their outputs side by side (DGCNN's skip links); the first
/// layer's kNN is `vertex_knn`, that of the vertex positions.
FeatureMatrix encode_vertices(const std::vector<GKEdgeConvLayer>& layers, const FeatureMatrix& vertices, const NeighbourLists& rings,
                              const NeighbourLists& vertex_knn);

}  // namespace skinpose
