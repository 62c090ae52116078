#pragma once
/// \file network_mesh.h
/// A user's mesh made ready for the networks: simplified to the model's network resolution
/// (a subset of its own vertices, so results carry back exactly where vertices were kept),
/// moved into the frame the networks were trained in (bounding-box centred, meters, +Y up),
/// with its static 1-ring and first kNN built once.

#include <Eigen/Core>

#include "skinpose/forward/pose_networks.h"
#include "skinpose/mesh/simplify.h"

namespace skinpose {

struct NetworkMesh {
  SimplifiedMesh simplified;  ///< kept_vertices index the user's mesh; mesh is in the user's frame
  Eigen::Vector3f centre;     ///< bounding-box centre of the kept vertices: the network frame's origin
  NetworkInput input;         ///< network frame

  int vertex_count() const { return simplified.mesh.vertex_count(); }
};

/// Throws InvalidInputError (starting with `name`) for a mesh with too few vertices.
NetworkMesh prepare_network_mesh(const Mesh& mesh, const NetworkConfig& config, const std::string& name);

}  // namespace skinpose
