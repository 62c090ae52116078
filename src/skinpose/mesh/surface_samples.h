#pragma once
/// \file surface_samples.h
/// Points spread evenly over a mesh's triangles, for questions a mesh's vertices answer too
/// coarsely (how much of a part lies near another, how far a point is from the surface): a
/// box's six faces have eight corners and no points between them.

#include <vector>

#include <Eigen/Core>

#include "skinpose/mesh/mesh.h"

namespace skinpose {

/// Each sample with its share of its triangle's area and the corner of its triangle it lies
/// nearest (whose per-vertex values it stands for).
struct SurfaceSamples {
  std::vector<Eigen::RowVector3f> points;
  std::vector<double> areas;
  std::vector<Eigen::Index> corners;

  /// Adds a barycentric grid over triangle `t` of `mesh`, no two neighbours further apart
  /// than `spacing` (at most 1000 steps along an edge).
  void add_triangle(const Mesh& mesh, Eigen::Index t, float spacing);

  /// The samples appended after this one's.
  void append(const SurfaceSamples& more);

  /// The points as rows [N,3] (for a PointGrid).
  Vertices matrix() const;
};

}  // namespace skinpose
