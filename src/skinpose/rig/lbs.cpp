#include "skinpose/rig/lbs.h"

#include <algorithm>

#include <fmt/format.h>

#include "skinpose/util/error.h"

namespace skinpose {

Transforms skinning_transforms(const JointPositions& joints, const std::vector<int>& parents,
                               const std::vector<Eigen::Matrix3f>& local_rotations, const Eigen::Vector3f& translation) {
  const auto count = static_cast<std::size_t>(joints.rows());
  if (parents.size() != count || local_rotations.size() != count) {
    throw InvalidInputError(fmt::format("lbs: {} joints, {} parents, {} rotations", count, parents.size(), local_rotations.size()));
  }
  std::vector<Eigen::Matrix4d> global(count);
  for (std::size_t j = 0; j < count; ++j) {
    const int parent = parents[j];
    if (parent >= static_cast<int>(j)) throw InvalidInputError("lbs: parents must precede their children");
    Eigen::Matrix4d local = Eigen::Matrix4d::Identity();
    local.topLeftCorner<3, 3>() = local_rotations[j].cast<double>();
    const Eigen::Vector3d joint = joints.row(static_cast<Eigen::Index>(j)).transpose().cast<double>();
    local.topRightCorner<3, 1>() = parent < 0 ? Eigen::Vector3d(joint + translation.cast<double>())
                                              : Eigen::Vector3d(joint - joints.row(parent).transpose().cast<double>());
    global[j] = parent < 0 ? local : Eigen::Matrix4d(global[parent] * local);
  }
  Transforms transforms(count);
  for (std::size_t j = 0; j < count; ++j) {
    // A_j = G_j · [I | −J_j]: only the translation changes.
    const Eigen::Vector3d joint = joints.row(static_cast<Eigen::Index>(j)).transpose().cast<double>();
    global[j].topRightCorner<3, 1>() -= global[j].topLeftCorner<3, 3>() * joint;
    transforms[j] = global[j].cast<float>();
  }
  return transforms;
}

JointPositions posed_joints(const JointPositions& joints, const Transforms& transforms) {
  JointPositions posed(joints.rows(), 3);
  for (Eigen::Index j = 0; j < joints.rows(); ++j) {
    posed.row(j) = (transforms[j].topLeftCorner<3, 3>() * joints.row(j).transpose() + transforms[j].topRightCorner<3, 1>()).transpose();
  }
  return posed;
}

Vertices skin_vertices(const Vertices& vertices, const JointIndices& vertex_joints, const JointWeights& vertex_weights,
                       const Transforms& transforms) {
  // Each transform minus the identity: zero wherever a joint does not move.
  std::vector<Eigen::Matrix<float, 3, 4>> motion(transforms.size());
  for (std::size_t j = 0; j < transforms.size(); ++j) {
    motion[j] = transforms[j].topRows<3>();
    motion[j].leftCols<3>() -= Eigen::Matrix3f::Identity();
  }
  Vertices posed(vertices.rows(), 3);
  for (Eigen::Index v = 0; v < vertices.rows(); ++v) {
    Eigen::Matrix<float, 3, 4> blended = Eigen::Matrix<float, 3, 4>::Zero();
    for (Eigen::Index k = 0; k < vertex_weights.cols(); ++k) {
      const float weight = vertex_weights(v, k);
      if (weight != 0.0f) blended += weight * motion[vertex_joints(v, k)];
    }
    posed.row(v) = vertices.row(v) + (blended.leftCols<3>() * vertices.row(v).transpose() + blended.col(3)).transpose();
  }
  return posed;
}

float joint_gap(const Transforms& transforms, const JointPositions& rest, const std::vector<int>& parents) {
  float gap = 0;
  for (std::size_t j = 0; j < transforms.size(); ++j) {
    if (parents[j] < 0) continue;
    const Eigen::Vector3f joint = rest.row(static_cast<Eigen::Index>(j)).transpose();
    const Eigen::Matrix4f& own = transforms[j];
    const Eigen::Matrix4f& parent = transforms[static_cast<std::size_t>(parents[j])];
    gap = std::max(gap, (own.topLeftCorner<3, 3>() * joint + own.topRightCorner<3, 1>() - parent.topLeftCorner<3, 3>() * joint -
                         parent.topRightCorner<3, 1>()).norm());
  }
  return gap;
}

}  // namespace skinpose
