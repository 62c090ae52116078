#include "skinpose/mesh/mesh_parts.h"

#include <Eigen/Geometry>

#include "skinpose/mesh/topology.h"

namespace skinpose {

MeshParts mesh_parts(const Mesh& mesh) {
  const Components components = connected_components(mesh.vertex_count(), mesh.triangles);
  MeshParts out;
  out.vertices.resize(static_cast<std::size_t>(components.count));
  out.areas.assign(static_cast<std::size_t>(components.count), 0.0);
  for (Eigen::Index v = 0; v < mesh.vertex_count(); ++v) out.vertices[static_cast<std::size_t>(components.labels[static_cast<std::size_t>(v)])].push_back(v);
  for (Eigen::Index f = 0; f < mesh.triangles.rows(); ++f) {
    const Eigen::Vector3f a = mesh.vertices.row(mesh.triangles(f, 0)), b = mesh.vertices.row(mesh.triangles(f, 1)),
                          c = mesh.vertices.row(mesh.triangles(f, 2));
    const double area = 0.5 * static_cast<double>((b - a).cross(c - a).norm());
    out.areas[static_cast<std::size_t>(components.labels[static_cast<std::size_t>(mesh.triangles(f, 0))])] += area;
    out.total_area += area;
  }
  return out;
}

}  // namespace skinpose
