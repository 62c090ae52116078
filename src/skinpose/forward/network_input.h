#pragma once
/// \file network_input.h
/// A mesh's static neighbourhoods for the networks, computed once per mesh.

#include "skinpose/forward/pose_networks.h"

namespace skinpose {

/// The 1-ring of every vertex [V,R], R = the largest degree, padded by repeating a vertex's
/// first neighbour (a repeat leaves a max unchanged). For a point cloud (no triangles) and
/// for isolated vertices, the ring is the `fallback_k` nearest points in xyz instead
/// (docs/design.md §5).
NeighbourLists padded_rings(const Vertices& vertices, const Triangles& triangles, int fallback_k = 8);

/// Vertices already in the network frame → the networks' input (rings and the kNN of `knn` points).
NetworkInput network_input(const Vertices& vertices, const Triangles& triangles, int knn);

}  // namespace skinpose
