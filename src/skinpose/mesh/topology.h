#pragma once
/// \file topology.h
/// Combinatorial structure of a triangle mesh: edges, vertex 1-rings, components, and the
/// edges that keep a mesh from being a closed 2-manifold.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "skinpose/mesh/mesh.h"

namespace skinpose {

using Edges = Eigen::Matrix<std::int32_t, Eigen::Dynamic, 2, Eigen::RowMajor>;

/// Unique undirected edges.
///   edges  [E,2] int32, each row (i, j) with i < j, rows sorted lexicographically
Edges unique_edges(const Triangles& triangles);

/// Vertex 1-rings in compressed sparse row form: the neighbours of v are
/// neighbors[offsets[v] .. offsets[v+1]), sorted ascending, each once.
struct VertexRings {
  std::vector<std::int32_t> offsets;    ///< [V+1]
  std::vector<std::int32_t> neighbors;  ///< [2E]
  int degree(int vertex) const { return offsets[vertex + 1] - offsets[vertex]; }
};
VertexRings vertex_rings(int vertex_count, const Triangles& triangles);

/// Connected components through shared edges; a vertex no triangle uses is a component of
/// its own (a point cloud has V components).
struct Components {
  std::vector<std::int32_t> labels;  ///< [V] component index, numbered by first vertex
  int count = 0;
  int isolated_vertices = 0;  ///< vertices that no triangle references
};
Components connected_components(int vertex_count, const Triangles& triangles);

/// Edges by how many triangles share them.
struct EdgeIncidence {
  long long edge_count = 0;
  long long boundary_edges = 0;      ///< used by exactly one triangle
  long long non_manifold_edges = 0;  ///< used by three or more triangles
};
EdgeIncidence edge_incidence(const Triangles& triangles);

/// V − E + F over the vertices that triangles reference (2 for a closed sphere-like mesh).
long long euler_characteristic(const Triangles& triangles);

}  // namespace skinpose
