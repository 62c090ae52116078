#include "skinpose/infer/network_mesh.h"

#include <fmt/format.h>

#include "skinpose/mesh/geometry.h"
#include "skinpose/forward/network_input.h"
#include "skinpose/util/error.h"

namespace skinpose {

NetworkMesh prepare_network_mesh(const Mesh& mesh, const NetworkConfig& config, const std::string& name) {
  // Below k+1 points the feature-space kNN is undefined.
  if (mesh.vertex_count() <= config.knn) {
    throw InvalidInputError(fmt::format("{}: {} vertices; the network needs more than {}", name, mesh.vertex_count(), config.knn));
  }
  NetworkMesh out;
  // A point cloud's static ring is its xyz kNN (ring_neighbors' fallback, docs/design.md §5).
  out.simplified = mesh.triangle_count() == 0 ? sample_point_cloud(mesh, config.network_vertices)
                                              : simplify_to_vertex_count(mesh, config.network_vertices);
  const Mesh& small = out.simplified.mesh;
  if (small.vertex_count() <= config.knn) {
    throw InvalidInputError(fmt::format("{}: only {} vertices are used by triangles", name, small.vertex_count()));
  }
  out.centre = bounding_box(small.vertices).center();
  const Vertices centred = small.vertices.rowwise() - out.centre.transpose();
  out.input = network_input(centred, small.triangles, config.knn);
  return out;
}

}  // namespace skinpose
