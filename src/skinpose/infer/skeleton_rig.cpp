#include "skinpose/infer/skeleton_rig.h"

#include <limits>

#include "skinpose/infer/prepared_mesh.h"
#include "skinpose/rig/human_bones.h"

namespace skinpose {

std::optional<Rig> welded_skeleton_rig(const Mesh& file_mesh, const CanonicalFrame& frame, const WeldedMesh& welded) {
  std::optional<Rig> file = human_rig(file_mesh);
  if (!file) return std::nullopt;
  Rig rig = *file;
  rig.joints = to_canonical(frame, Vertices(file->joints));
  // A welded vertex is its first original vertex (weld_vertices keeps first occurrences).
  const auto count = static_cast<Eigen::Index>(welded.mesh.vertex_count());
  rig.vertex_joints.resize(count, file->vertex_joints.cols());
  rig.vertex_weights.resize(count, file->vertex_weights.cols());
  std::vector<bool> seen(static_cast<std::size_t>(count), false);
  for (std::size_t v = 0; v < welded.original_to_welded.size(); ++v) {
    const std::int32_t w = welded.original_to_welded[v];
    if (seen[static_cast<std::size_t>(w)]) continue;
    seen[static_cast<std::size_t>(w)] = true;
    rig.vertex_joints.row(w) = file->vertex_joints.row(static_cast<Eigen::Index>(v));
    rig.vertex_weights.row(w) = file->vertex_weights.row(static_cast<Eigen::Index>(v));
  }
  return rig;
}

void extend_to_added_vertices(Rig& rig, const Vertices& vertices) {
  const Eigen::Index own = rig.vertex_weights.rows();
  if (vertices.rows() <= own) return;
  rig.vertex_joints.conservativeResize(vertices.rows(), Eigen::NoChange);
  rig.vertex_weights.conservativeResize(vertices.rows(), Eigen::NoChange);
  // Densifying only splits low-poly figures (a few hundred vertices): a plain search will do.
  for (Eigen::Index v = own; v < vertices.rows(); ++v) {
    Eigen::Index nearest = 0;
    float best = std::numeric_limits<float>::infinity();
    for (Eigen::Index u = 0; u < own; ++u) {
      const float d = (vertices.row(u) - vertices.row(v)).squaredNorm();
      if (d < best) best = d, nearest = u;
    }
    rig.vertex_joints.row(v) = rig.vertex_joints.row(nearest);
    rig.vertex_weights.row(v) = rig.vertex_weights.row(nearest);
  }
}

NetworkRig network_skeleton_rig(const PreparedMesh& mesh, int joint_count) {
  const Rig& rig = *mesh.skeleton_rig;
  const std::vector<std::int32_t>& kept = mesh.network.simplified.kept_vertices;
  NetworkRig out;
  out.weights = FeatureMatrix::Zero(static_cast<Eigen::Index>(kept.size()), joint_count);
  for (std::size_t i = 0; i < kept.size(); ++i) {
    for (Eigen::Index k = 0; k < rig.vertex_weights.cols(); ++k) {
      out.weights(static_cast<Eigen::Index>(i), rig.vertex_joints(kept[i], k)) += rig.vertex_weights(kept[i], k);
    }
  }
  out.joints = rig.joints.rowwise() - mesh.network.centre.transpose();
  return out;
}

}  // namespace skinpose
