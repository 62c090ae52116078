#include "skinpose/body/skinning_fit.h"

#include <Eigen/LU>
#include <Eigen/SVD>

#include "skinpose/util/error.h"

namespace skinpose {

namespace {

/// The rotation nearest a cross-covariance Σ w y xᵀ (Kabsch: no reflection).
Eigen::Matrix3d nearest_rotation(const Eigen::Matrix3d& covariance) {
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(covariance, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
  return svd.matrixU() * d * svd.matrixV().transpose();
}

}  // namespace

Transforms fit_joint_transforms(const Vertices& rest, const Vertices& deformed, const JointIndices& vertex_joints,
                                const JointWeights& vertex_weights, const std::vector<int>& parents, float min_weight) {
  if (rest.rows() != deformed.rows() || rest.rows() != vertex_weights.rows() || vertex_joints.rows() != vertex_weights.rows()) {
    throw InvalidInputError("skinning fit: rest, deformed and weights differ in vertex count");
  }
  const std::size_t joints = parents.size();
  // Weighted first and second moments per joint, in double: sums over thousands of points.
  std::vector<double> mass(joints, 0.0);
  std::vector<Eigen::Vector3d> rest_sum(joints, Eigen::Vector3d::Zero()), deformed_sum(joints, Eigen::Vector3d::Zero());
  std::vector<Eigen::Matrix3d> cross(joints, Eigen::Matrix3d::Zero());
  for (Eigen::Index k = 0; k < rest.rows(); ++k) {
    const Eigen::Vector3d x = rest.row(k).transpose().cast<double>(), y = deformed.row(k).transpose().cast<double>();
    for (Eigen::Index s = 0; s < vertex_weights.cols(); ++s) {
      const double w = vertex_weights(k, s);
      if (w <= 0) continue;
      const auto j = static_cast<std::size_t>(vertex_joints(k, s));
      if (j >= joints) throw InvalidInputError("skinning fit: joint index out of range");
      mass[j] += w;
      rest_sum[j] += w * x;
      deformed_sum[j] += w * y;
      cross[j] += w * y * x.transpose();
    }
  }
  Transforms transforms(joints, Eigen::Matrix4f::Identity());
  for (std::size_t j = 0; j < joints; ++j) {
    if (parents[j] >= static_cast<int>(j)) throw InvalidInputError("skinning fit: parents must precede children");
    if (mass[j] < min_weight) {
      if (parents[j] >= 0) transforms[j] = transforms[static_cast<std::size_t>(parents[j])];
      continue;
    }
    const Eigen::Vector3d mx = rest_sum[j] / mass[j], my = deformed_sum[j] / mass[j];
    const Eigen::Matrix3d covariance = cross[j] / mass[j] - my * mx.transpose();
    const Eigen::Matrix3d r = nearest_rotation(covariance);
    transforms[j].topLeftCorner<3, 3>() = r.cast<float>();
    transforms[j].topRightCorner<3, 1>() = (my - r * mx).cast<float>();
  }
  return transforms;
}

ArticulatedPose fit_articulated_pose(const Vertices& rest, const Vertices& deformed, const JointIndices& vertex_joints, const JointWeights& vertex_weights,
                                     const JointPositions& joints, const std::vector<int>& parents, float min_weight) {
  const std::size_t count = parents.size();
  if (static_cast<std::size_t>(joints.rows()) != count) throw InvalidInputError("articulated fit: joints and parents differ in count");
  if (count == 0 || parents[0] >= 0) throw InvalidInputError("articulated fit: the first joint must be the root");
  const Transforms free = fit_joint_transforms(rest, deformed, vertex_joints, vertex_weights, parents, min_weight);
  std::vector<Eigen::Matrix3d> global(count, Eigen::Matrix3d::Identity());
  std::vector<Eigen::Vector3d> posed(count);  // joint positions
  global[0] = free[0].topLeftCorner<3, 3>().cast<double>();
  posed[0] = (free[0].topLeftCorner<3, 3>() * joints.row(0).transpose() + free[0].topRightCorner<3, 1>()).cast<double>();
  // Each joint's points about its rest position and its posed pivot: Σ w (y − P_j)(x − J_j)ᵀ
  // = Σ w y xᵀ − (Σ w y) J_jᵀ − P_j (Σ w x)ᵀ + m P_j J_jᵀ, from the moments summed once.
  std::vector<double> mass(count, 0.0);
  std::vector<Eigen::Vector3d> rest_sum(count, Eigen::Vector3d::Zero()), deformed_sum(count, Eigen::Vector3d::Zero());
  std::vector<Eigen::Matrix3d> cross(count, Eigen::Matrix3d::Zero());
  for (Eigen::Index k = 0; k < rest.rows(); ++k) {
    const Eigen::Vector3d x = rest.row(k).transpose().cast<double>(), y = deformed.row(k).transpose().cast<double>();
    for (Eigen::Index s = 0; s < vertex_weights.cols(); ++s) {
      const double w = vertex_weights(k, s);
      if (w <= 0) continue;
      const auto j = static_cast<std::size_t>(vertex_joints(k, s));
      mass[j] += w, rest_sum[j] += w * x, deformed_sum[j] += w * y, cross[j] += w * y * x.transpose();
    }
  }
  for (std::size_t j = 1; j < count; ++j) {
    const auto parent = static_cast<std::size_t>(parents[j]);
    if (parents[j] < 0) throw InvalidInputError("articulated fit: one root only");
    const Eigen::Vector3d joint = joints.row(static_cast<Eigen::Index>(j)).transpose().cast<double>();
    posed[j] = posed[parent] + global[parent] * (joint - joints.row(static_cast<Eigen::Index>(parent)).transpose().cast<double>());
    if (mass[j] < min_weight) {
      global[j] = global[parent];
      continue;
    }
    const Eigen::Matrix3d about = cross[j] - deformed_sum[j] * joint.transpose() - posed[j] * rest_sum[j].transpose() + mass[j] * posed[j] * joint.transpose();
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
