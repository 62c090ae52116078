#pragma once
/// \file geometry.h
/// Measures of a mesh's embedding: bounding box, area, degenerate triangles.

#include <Eigen/Core>

#include "skinpose/mesh/mesh.h"

namespace skinpose {

struct BoundingBox {
  Eigen::Vector3f lower;
  Eigen::Vector3f upper;
  Eigen::Vector3f center() const { return 0.5f * (lower + upper); }
  Eigen::Vector3f extent() const { return upper - lower; }
  float diagonal() const { return extent().norm(); }
};

/// Axis-aligned bounds of vertices [V,3]; V must be > 0.
BoundingBox bounding_box(const Vertices& vertices);

/// Sum of triangle areas, in squared mesh units (accumulated in double).
double surface_area(const Mesh& mesh);

/// Triangles with a repeated vertex index, or whose area is below 1e-12 of the squared
/// bounding-box diagonal (collinear or coincident corners).
long long count_degenerate_triangles(const Mesh& mesh);

}  // namespace skinpose
