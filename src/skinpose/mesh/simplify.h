#pragma once
/// \file simplify.h
/// Simplification that keeps a subset of the original vertices (meshoptimizer's
/// edge-collapse simplifier never moves or invents a vertex), so per-vertex data such as
/// ground-truth skinning weights carries over exactly.

#include <cstdint>
#include <vector>

#include "skinpose/mesh/mesh.h"

namespace skinpose {

struct SimplifiedMesh {
  /// kept_vertices  [V'] ascending indices into the original vertices
  std::vector<std::int32_t> kept_vertices;
  /// mesh: the kept vertices (in kept_vertices order) and the simplified triangles
  Mesh mesh;
  /// the simplifier's relative error (fraction of the mesh extent)
  float relative_error = 0.0f;
};

/// Simplifies `mesh` until about `target_vertices` vertices remain (within 2%, or as close
/// as the simplifier gets). Deterministic. A mesh already at or below the target is
/// returned whole (isolated vertices dropped).
SimplifiedMesh simplify_to_vertex_count(const Mesh& mesh, int target_vertices);

/// For a point cloud (no triangles): about `target_points` of its points by farthest-point
/// sampling from point 0 (even coverage, deterministic), kept in ascending index order. A
/// cloud already at or below the target is returned whole.
SimplifiedMesh sample_point_cloud(const Mesh& cloud, int target_points);

}  // namespace skinpose
