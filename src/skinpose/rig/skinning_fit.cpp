#include "skinpose/rig/skinning_fit.h"

#include <Eigen/LU>

#include "skinpose/mesh/nearest_rotation.h"
#include "skinpose/util/error.h"

namespace skinpose {

namespace {

/// Weighted first and second moments of each joint's points, in double: sums over thousands.
struct JointMoments {
  std::vector<double> mass;
  std::vector<Eigen::Vector3d> rest_sum, deformed_sum;
  std::vector<Eigen::Matrix3d> cross;  ///< Σ w y xᵀ
};

JointMoments joint_moments(const Vertices& rest, const Vertices& deformed, const JointIndices& vertex_joints, const JointWeights& vertex_weights,
                           std::size_t joints) {
  if (rest.rows() != deformed.rows() || rest.rows() != vertex_weights.rows() || vertex_joints.rows() != vertex_weights.rows()) {
    throw InvalidInputError("skinning fit: rest, deformed and weights differ in vertex count");
  }
  JointMoments m{std::vector<double>(joints, 0.0), std::vector<Eigen::Vector3d>(joints, Eigen::Vector3d::Zero()),
                 std::vector<Eigen::Vector3d>(joints, Eigen::Vector3d::Zero()), std::vector<Eigen::Matrix3d>(joints, Eigen::Matrix3d::Zero())};
  for (Eigen::Index k = 0; k < rest.rows(); ++k) {
    const Eigen::Vector3d x = rest.row(k).transpose().cast<double>(), y = deformed.row(k).transpose().cast<double>();
    for (Eigen::Index s = 0; s < vertex_weights.cols(); ++s) {
      const double w = vertex_weights(k, s);
      if (w <= 0) continue;
      const auto j = static_cast<std::size_t>(vertex_joints(k, s));
      if (j >= joints) throw InvalidInputError("skinning fit: joint index out of range");
      m.mass[j] += w;
      m.rest_sum[j] += w * x;
      m.deformed_sum[j] += w * y;
      m.cross[j] += w * y * x.transpose();
    }
  }
  return m;
}

/// The rigid transform best mapping joint j's rest points onto its deformed ones (mass > 0).
Eigen::Matrix4f rigid_fit(const JointMoments& m, std::size_t j) {
  const Eigen::Vector3d mx = m.rest_sum[j] / m.mass[j], my = m.deformed_sum[j] / m.mass[j];
  const Eigen::Matrix3d r = nearest_rotation(m.cross[j] / m.mass[j] - my * mx.transpose());
  Eigen::Matrix4f transform = Eigen::Matrix4f::Identity();
  transform.topLeftCorner<3, 3>() = r.cast<float>();
  transform.topRightCorner<3, 1>() = (my - r * mx).cast<float>();
  return transform;
}

}  // namespace

Transforms fit_joint_transforms(const Vertices& rest, const Vertices& deformed, const JointIndices& vertex_joints,
                                const JointWeights& vertex_weights, const std::vector<int>& parents, float min_weight) {
  const std::size_t joints = parents.size();
  const JointMoments m = joint_moments(rest, deformed, vertex_joints, vertex_weights, joints);
  Transforms transforms(joints, Eigen::Matrix4f::Identity());
  for (std::size_t j = 0; j < joints; ++j) {
    if (parents[j] >= static_cast<int>(j)) throw InvalidInputError("skinning fit: parents must precede children");
    if (m.mass[j] < min_weight) {
      if (parents[j] >= 0) transforms[j] = transforms[static_cast<std::size_t>(parents[j])];
      continue;
    }
    transforms[j] = rigid_fit(m, j);
  }
  return transforms;
}

ArticulatedPose fit_articulated_pose(const Vertices& rest, const Vertices& deformed, const JointIndices& vertex_joints, const JointWeights& vertex_weights,
                                     const JointPositions& joints, const std::vector<int>& parents, float min_weight) {
  const std::size_t count = parents.size();
  if (static_cast<std::size_t>(joints.rows()) != count) throw InvalidInputError("articulated fit: joints and parents differ in count");
  if (count == 0 || parents[0] >= 0) throw InvalidInputError("articulated fit: the first joint must be the root");
  const JointMoments m = joint_moments(rest, deformed, vertex_joints, vertex_weights, count);
  const Eigen::Matrix4f root = m.mass[0] < min_weight ? Eigen::Matrix4f::Identity() : rigid_fit(m, 0);
  std::vector<Eigen::Matrix3d> global(count, Eigen::Matrix3d::Identity());
  std::vector<Eigen::Vector3d> posed(count);  // joint positions
  global[0] = root.topLeftCorner<3, 3>().cast<double>();
  posed[0] = (root.topLeftCorner<3, 3>() * joints.row(0).transpose() + root.topRightCorner<3, 1>()).cast<double>();
  // Each joint's points about its rest position and its posed pivot: Σ w (y − P_j)(x − J_j)ᵀ
  // = Σ w y xᵀ − (Σ w y) J_jᵀ − P_j (Σ w x)ᵀ + m P_j J_jᵀ, from the moments summed once.
  for (std::size_t j = 1; j < count; ++j) {
    const auto parent = static_cast<std::size_t>(parents[j]);
    if (parents[j] < 0 || parents[j] >= static_cast<int>(j)) throw InvalidInputError("articulated fit: one root, and parents before their children");
    const Eigen::Vector3d joint = joints.row(static_cast<Eigen::Index>(j)).transpose().cast<double>();
    posed[j] = posed[parent] + global[parent] * (joint - joints.row(static_cast<Eigen::Index>(parent)).transpose().cast<double>());
    if (m.mass[j] < min_weight) {
      global[j] = global[parent];
      continue;
    }
    const Eigen::Matrix3d about =
        m.cross[j] - m.deformed_sum[j] * joint.transpose() - posed[j] * m.rest_sum[j].transpose() + m.mass[j] * posed[j] * joint.transpose();
    global[j] = nearest_rotation(about);
  }
  ArticulatedPose pose;
  for (std::size_t j = 0; j < count; ++j) {
    pose.local_rotations.push_back((parents[j] < 0 ? global[j] : Eigen::Matrix3d(global[static_cast<std::size_t>(parents[j])].transpose() * global[j])).cast<float>());
  }
  pose.translation = (posed[0] - joints.row(0).transpose().cast<double>()).cast<float>();
  return pose;
}

}  // namespace skinpose
