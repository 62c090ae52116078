#pragma once
/// \file pose_networks.h
/// The two networks as inference calls them: meshes at network resolution in, rigs and posed
/// vertices out, as plain matrices. Two implementations: ForwardNetworks (forward_networks.h,
/// no LibTorch: what `skinpose rig`, `transfer` and `serve` run) and TorchNetworks
/// (nn/torch_networks.h: a LibTorch model, on its device, as training validates it).

#include <vector>

#include "skinpose/forward/feature_matrix.h"
#include "skinpose/forward/network_config.h"
#include "skinpose/mesh/mesh.h"
#include "skinpose/mesh/rig.h"

namespace skinpose {

/// A mesh as the networks take it: the network frame (bounding-box centred, meters, +Y up).
struct NetworkInput {
  FeatureMatrix vertices;  ///< [V,3]
  NeighbourLists rings;    ///< [V,R] 1-rings, padded (network_input.h)
  NeighbourLists knn;      ///< [V,k] the vertices' own kNN, nearest first
  int vertex_count() const { return static_cast<int>(vertices.rows()); }
};

/// The rigging network's output for one mesh, in the network frame.
struct NetworkRig {
  FeatureMatrix weights;   ///< [V,J], Sparse-Softmax: at most k non-zero per row
  JointPositions joints;   ///< [J,3]
};

class PoseNetworks {
 public:
  virtual ~PoseNetworks() = default;
  virtual const NetworkConfig& config() const = 0;
  /// The rigs of meshes with equal vertex counts (one batch).
  virtual std::vector<NetworkRig> rig(const std::vector<const NetworkInput*>& meshes) = 0;
  /// The source posed like each reference (equal vertex counts among the references):
  /// [V_source,3] per reference, network frame. The rigs are the rigging network's own.
  virtual std::vector<Vertices> transfer(const NetworkInput& source, const NetworkRig& source_rig, const std::vector<const NetworkInput*>& references,
                                         const std::vector<NetworkRig>& reference_rigs) = 0;
};

}  // namespace skinpose
