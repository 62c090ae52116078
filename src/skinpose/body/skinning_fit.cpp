#include "skinpose/body/skinning_fit.h"

#include <Eigen/LU>
#include <Eigen/SVD>

#include "skinpose/util/error.h"

namespace skinpose {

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
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(covariance, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
    d(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
    const Eigen::Matrix3d r = svd.matrixU() * d * svd.matrixV().transpose();
    transforms[j].topLeftCorner<3, 3>() = r.cast<float>();
    transforms[j].topRightCorner<3, 1>() = (my - r * mx).cast<float>();
  }
  return transforms;
}

}  // namespace skinpose
