#pragma once
/// \file subset_interpolation.h
/// Carries per-vertex values known on a subset of a mesh's vertices (the ones a simplified
/// mesh kept) to every vertex: each other vertex starts from its nearest known vertex along
/// the mesh's edges (multi-source Dijkstra, so values never leak across a gap between legs
/// or fingers), then Gauss–Seidel sweeps relax the unknown vertices towards the mean of their
/// 1-ring (a discrete harmonic fill with the known values held fixed), which removes the
/// steps between the nearest-vertex regions. Vertices no edge path connects to a known
/// vertex (another component, a point cloud) take their nearest known vertex in space.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "skinpose/mesh/mesh.h"
#include "skinpose/mesh/topology.h"

namespace skinpose {

class SubsetInterpolator {
 public:
  /// known  [K] distinct indices into `mesh`'s vertices, in the order of the values' rows.
  SubsetInterpolator(const Mesh& mesh, std::vector<std::int32_t> known, int smoothing_sweeps = 8);

  /// values [K,C] at the known vertices → [V,C] at every vertex (known rows unchanged).
  VertexValues interpolate(const VertexValues& values) const;

  /// For each vertex, the row of its nearest known vertex (along edges, else in space).
  const std::vector<std::int32_t>& nearest_known() const { return nearest_; }

 private:
  std::vector<std::int32_t> known_;
  std::vector<std::int32_t> nearest_;   ///< [V] row into the values
  std::vector<std::uint8_t> is_known_;  ///< [V]
  VertexRings rings_;
  int sweeps_;
};

}  // namespace skinpose
