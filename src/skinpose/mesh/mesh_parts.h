#pragma once
/// \file mesh_parts.h
/// A mesh's separate parts (connected components) with their vertices and surface areas:
/// what rigid small parts (infer/pose_transfer.cpp) and layered parts (layer_weights.h) are
/// chosen from.

#include <vector>

#include "skinpose/mesh/mesh.h"

namespace skinpose {

struct MeshParts {
  std::vector<std::vector<Eigen::Index>> vertices;  ///< [P] each part's vertices, ascending
  std::vector<double> areas;                        ///< [P] each part's surface area
  double total_area = 0;
};

/// Parts numbered as connected_components numbers them (by first vertex); a vertex no
/// triangle uses is a part of its own, of area 0.
MeshParts mesh_parts(const Mesh& mesh);

}  // namespace skinpose
