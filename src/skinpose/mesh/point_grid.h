#pragma once
/// \file point_grid.h
/// Points bucketed in a uniform grid of about one point per cell, for exact nearest-point
/// queries in about constant time (metrics compare meshes of 50k vertices; layered parts
/// look for the surface beneath them).

#include <limits>
#include <vector>

#include "skinpose/mesh/mesh.h"

namespace skinpose {

class PointGrid {
 public:
  /// `points` [N,3], N ≥ 1, must outlive the grid.
  explicit PointGrid(const Vertices& points);

  struct Nearest {
    Eigen::Index index = -1;  ///< row of the nearest point
    float squared = 0;        ///< its squared distance
  };
  /// The nearest point, or with `within`, the nearest no further than that (index -1 when
  /// none is: a search that stops there, however far the nearest would be).
  Nearest nearest(const Eigen::RowVector3f& p, float within = std::numeric_limits<float>::infinity()) const;

 private:
  Eigen::Vector3i cell_of(const Eigen::RowVector3f& p) const;
  int flat(const Eigen::Vector3i& c) const { return (c[0] * size_[1] + c[1]) * size_[2] + c[2]; }

  const Vertices& points_;
  Eigen::Vector3f origin_;
  float cell_ = 1;
  int size_[3] = {1, 1, 1};
  std::vector<int> start_, order_;
};

}  // namespace skinpose
