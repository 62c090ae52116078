#include "skinpose/infer/prepared_mesh.h"

#include <algorithm>
#include <cstdint>

#include "skinpose/infer/body_plan.h"
#include "skinpose/infer/skeleton_rig.h"
#include "skinpose/infer/user_frame.h"
#include "skinpose/mesh/hidden_parts.h"
#include "skinpose/mesh/subdivide.h"
#include "skinpose/rig/skeleton.h"

namespace skinpose {

namespace {

/// Vertices the networks see: those of the seen triangles, and those of no triangle at all
/// (a point cloud's points; a mesh of a few faces among many points is refused later, not
/// subdivided here).
long long seen_vertex_count(const Mesh& mesh, const Triangles& seen) {
  std::vector<std::uint8_t> used(static_cast<std::size_t>(mesh.vertex_count()), 0);
  for (Eigen::Index k = 0; k < mesh.triangles.size(); ++k) used[static_cast<std::size_t>(mesh.triangles.data()[k])] = 1;
  long long count = std::count(used.begin(), used.end(), std::uint8_t{0});
  for (Eigen::Index k = 0; k < seen.size(); ++k) {
    std::uint8_t& mark = used[static_cast<std::size_t>(seen.data()[k])];
    count += mark == 1 ? 1 : 0;
    mark = 2;
  }
  return count;
}

/// Subdivision stops before it would make more triangles than this (a file of many
/// degenerate triangles on one vertex never gains vertices).
constexpr Eigen::Index kMaxDensifiedTriangles = 1'000'000;

/// What the networks see of a welded mesh: its vertices, and the triangles of the parts
/// `hidden` does not mark (mesh/hidden_parts.h).
///
/// The networks learnt bodies of 700-1500 vertices, and a low-poly figure (minetest's player:
/// seven boxes, 56 corners) reaches them as a few scattered points. Midpoint subdivision of
/// what they see adds vertices on its edges, the original ones keeping their indices (so the
/// way back to the file, WeldedMesh::original_to_welded, still holds), until they see
/// `minimum` vertices; `mesh` becomes that, with the hidden parts' triangles as they were.
Mesh seen_densified(Mesh& mesh, const std::vector<std::uint8_t>& hidden, int minimum) {
  SeenTriangles split = split_seen(mesh, hidden);
  Mesh seen;
  seen.vertices = mesh.vertices;
  seen.triangles = std::move(split.seen);
  const auto too_few = [&] { return seen.triangle_count() > 0 && seen_vertex_count(mesh, seen.triangles) < minimum; };
  if (!too_few()) return seen;
  for (int step = 0; step < 8 && too_few() && 4 * seen.triangle_count() <= kMaxDensifiedTriangles; ++step) {
    seen = subdivide_midpoints(seen).mesh;
    Mesh dense;  // as subdivision leaves it: no texture coordinates or objects
    dense.vertices = seen.vertices;
    dense.triangles.resize(seen.triangle_count() + split.hidden.rows(), 3);
    dense.triangles << seen.triangles, split.hidden;
    mesh = std::move(dense);
  }
  return seen;
}

}  // namespace

PreparedMesh prepare_mesh(const Mesh& file_mesh, const FrameOptions& options, const NetworkConfig& config, const std::string& name,
                          bool file_skeleton) {
  require_body_plan(file_mesh, config, name);
  const FrameOptions frame = with_body_plan(options, config);
  PreparedMesh prepared;
  prepared.frame = canonical_frame(file_mesh, frame, name);
  prepared.welded = weld_vertices(to_canonical(prepared.frame, file_mesh));
  if (file_skeleton && config.skeleton == human_skeleton()) prepared.skeleton_rig = welded_skeleton_rig(file_mesh, prepared.frame, prepared.welded);
  // The networks see the body, not the cards beside it or the body inside its shells; the
  // hidden parts' vertices take the rig of the nearest vertex they see.
  const std::vector<std::uint8_t> hidden = hidden_vertices(prepared.welded.mesh);
  // Fewer points than the networks' k neighbours are no body (prepare_network_mesh refuses
  // them): no subdivision.
  const int minimum = prepared.welded.mesh.vertex_count() > config.knn ? config.network_vertices / 2 : 0;
  const Mesh seen = seen_densified(prepared.welded.mesh, hidden, minimum);
  if (prepared.skeleton_rig) extend_to_added_vertices(*prepared.skeleton_rig, prepared.welded.mesh.vertices);
  prepared.network = prepare_network_mesh(seen, config, name);
  return prepared;
}

namespace {

/// Row vectors turned: v ← R v, i.e. rows ← rows Rᵀ.
template <class Matrix>
void rotate_rows(Matrix& rows, const Eigen::Matrix3f& rotation) {
  rows = (rows * rotation.transpose()).eval();
}

/// The mesh and its frame turned by `rotation` about the canonical frame's origin.
void turn_by(PreparedMesh& mesh, const Eigen::Matrix3f& rotation) {
  mesh.rotation = rotation * mesh.rotation;
  mesh.frame.rotation = rotation * mesh.frame.rotation;
  rotate_rows(mesh.welded.mesh.vertices, rotation);
  rotate_rows(mesh.network.simplified.mesh.vertices, rotation);
  rotate_rows(mesh.network.input.vertices, rotation);
  mesh.network.centre = rotation * mesh.network.centre;
  if (mesh.skeleton_rig) rotate_rows(mesh.skeleton_rig->joints, rotation);
}

}  // namespace

void rotate(PreparedMesh& mesh, const Eigen::Matrix3f& rotation) {
  turn_by(mesh, rotation);
  FeatureMatrix& input = mesh.network.input.vertices;
  if (input.rows() == 0) return;
  const Eigen::Vector3f shift = 0.5f * (input.colwise().minCoeff() + input.colwise().maxCoeff()).transpose();
  input.rowwise() -= shift.transpose();
  mesh.network.centre += shift;
}

void turn_around(PreparedMesh& mesh) {
  // A half turn about the vertical keeps a centred bounding box centred.
  turn_by(mesh, turn_around_rotation());
  mesh.turned = !mesh.turned;
}


}  // namespace skinpose
