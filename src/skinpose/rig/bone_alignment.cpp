#include "skinpose/rig/bone_alignment.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>

#include "skinpose/util/error.h"

namespace skinpose {

namespace {

/// The proper rotation R minimising Σ ‖R a_i − b_i‖² (Kabsch); a, b [3,n].
Eigen::Matrix3f kabsch(const Eigen::Matrix3Xf& a, const Eigen::Matrix3Xf& b) {
  const Eigen::Matrix3f covariance = b * a.transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3f> svd(covariance, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3f d = Eigen::Matrix3f::Identity();
  d(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0f : 1.0f;
  return svd.matrixU() * d * svd.matrixV().transpose();
}

}  // namespace

std::vector<Eigen::Matrix3f> bone_aligning_rotations(const JointPositions& source, const JointPositions& reference,
                                                     const std::vector<int>& parents) {
  const auto joints = static_cast<Eigen::Index>(parents.size());
  if (source.rows() != joints || reference.rows() != joints) throw InvalidInputError("bone alignment: joint counts differ");
  std::vector<std::vector<int>> children(parents.size());
  for (Eigen::Index j = 0; j < joints; ++j) {
    if (parents[j] >= j) throw InvalidInputError("bone alignment: parents must precede children");
    if (parents[j] >= 0) children[static_cast<std::size_t>(parents[j])].push_back(static_cast<int>(j));
  }
  std::vector<Eigen::Matrix3f> rotations(parents.size(), Eigen::Matrix3f::Identity());
  for (Eigen::Index j = 0; j < joints; ++j) {
    const Eigen::Matrix3f inherited = parents[j] < 0 ? Eigen::Matrix3f::Identity() : rotations[static_cast<std::size_t>(parents[j])];
    const std::vector<int>& bones = children[static_cast<std::size_t>(j)];
    Eigen::Matrix3Xf from(3, bones.size()), to(3, bones.size());
    int used = 0;
    for (const int c : bones) {
      const Eigen::Vector3f a = inherited * (source.row(c) - source.row(j)).transpose();
      const Eigen::Vector3f b = (reference.row(c) - reference.row(j)).transpose();
      if (a.norm() < 1e-6f || b.norm() < 1e-6f) continue;  // a zero-length bone has no direction
      from.col(used) = a.normalized();
      to.col(used) = b.normalized();
      ++used;
    }
    Eigen::Matrix3f turn = Eigen::Matrix3f::Identity();
    if (used == 1) {
      turn = Eigen::Quaternionf::FromTwoVectors(from.col(0), to.col(0)).toRotationMatrix();
    } else if (used > 1) {
      turn = kabsch(from.leftCols(used), to.leftCols(used));
    }
    rotations[static_cast<std::size_t>(j)] = turn * inherited;
  }
  return rotations;
}

Transforms bone_aligning_transforms(const JointPositions& source, const JointPositions& reference, const std::vector<int>& parents) {
  const std::vector<Eigen::Matrix3f> rotations = bone_aligning_rotations(source, reference, parents);
  JointPositions posed(source.rows(), 3);
  Transforms transforms(parents.size(), Eigen::Matrix4f::Identity());
  for (Eigen::Index j = 0; j < source.rows(); ++j) {
    const int parent = parents[j];
    if (parent < 0) {
      posed.row(j) = source.row(j);
    } else {
      posed.row(j) = posed.row(parent) + (rotations[static_cast<std::size_t>(parent)] * (source.row(j) - source.row(parent)).transpose()).transpose();
    }
    const Eigen::Matrix3f& r = rotations[static_cast<std::size_t>(j)];
    Eigen::Matrix4f& a = transforms[static_cast<std::size_t>(j)];
    a.topLeftCorner<3, 3>() = r;
    a.topRightCorner<3, 1>() = posed.row(j).transpose() - r * source.row(j).transpose();
  }
  return transforms;
}

}  // namespace skinpose
