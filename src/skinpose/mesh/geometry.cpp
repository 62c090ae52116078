#include "skinpose/mesh/geometry.h"

#include <Eigen/Geometry>

namespace skinpose {

namespace {

double triangle_area(const Mesh& mesh, Eigen::Index f) {
  const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(f, 0)).cast<double>();
  const Eigen::Vector3d b = mesh.vertices.row(mesh.triangles(f, 1)).cast<double>();
  const Eigen::Vector3d c = mesh.vertices.row(mesh.triangles(f, 2)).cast<double>();
  return 0.5 * (b - a).cross(c - a).norm();
}

}  // namespace

BoundingBox bounding_box(const Vertices& vertices) {
  return {vertices.colwise().minCoeff().transpose(), vertices.colwise().maxCoeff().transpose()};
}

double surface_area(const Mesh& mesh) {
  double area = 0.0;
  for (Eigen::Index f = 0; f < mesh.triangles.rows(); ++f) area += triangle_area(mesh, f);
  return area;
}

long long count_degenerate_triangles(const Mesh& mesh) {
  if (mesh.vertex_count() == 0) return 0;
  const double diagonal = bounding_box(mesh.vertices).diagonal();
  const double threshold = 1e-12 * diagonal * diagonal;
  long long count = 0;
  for (Eigen::Index f = 0; f < mesh.triangles.rows(); ++f) {
    const auto t = mesh.triangles.row(f);
    if (t(0) == t(1) || t(1) == t(2) || t(0) == t(2) || triangle_area(mesh, f) <= threshold) ++count;
  }
  return count;
}

}  // namespace skinpose
