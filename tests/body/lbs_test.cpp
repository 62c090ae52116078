#include "skinpose/rig/lbs.h"

#include <numbers>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

namespace skinpose {
namespace {

/// A two-bone arm along +X: shoulder at 0, elbow at 1, hand at 2.
struct Arm {
  JointPositions joints = (JointPositions(3, 3) << 0, 0, 0, 1, 0, 0, 2, 0, 0).finished();
  std::vector<int> parents = {-1, 0, 1};
};

TEST(Lbs, IdentityRotationsLeaveEverythingInPlace) {
  const Arm arm;
  const std::vector<Eigen::Matrix3f> rest(3, Eigen::Matrix3f::Identity());
  const Transforms transforms = skinning_transforms(arm.joints, arm.parents, rest);
  for (const auto& transform : transforms) EXPECT_TRUE(transform.isIdentity(1e-7f));
  Vertices vertices(2, 3);
  vertices << 0.5f, 0.1f, 0, 1.5f, -0.1f, 0.2f;
  JointIndices joints(2, 2);
  joints << 0, 1, 1, 2;
  JointWeights weights(2, 2);
  weights << 0.5f, 0.5f, 0.25f, 0.75f;
  EXPECT_EQ(skin_vertices(vertices, joints, weights, transforms), vertices);
}

TEST(Lbs, ElbowRotationMatchesHandComputation) {
  const Arm arm;
  std::vector<Eigen::Matrix3f> rotations(3, Eigen::Matrix3f::Identity());
  rotations[1] = Eigen::AngleAxisf(std::numbers::pi_v<float> / 2, Eigen::Vector3f::UnitZ()).toRotationMatrix();
  const Transforms transforms = skinning_transforms(arm.joints, arm.parents, rotations, Eigen::Vector3f(0, 0, 3));
  const JointPositions posed = posed_joints(arm.joints, transforms);
  EXPECT_TRUE(posed.row(0).isApprox(Eigen::RowVector3f(0, 0, 3)));
  EXPECT_TRUE(posed.row(1).isApprox(Eigen::RowVector3f(1, 0, 3)));
  EXPECT_TRUE(posed.row(2).isApprox(Eigen::RowVector3f(1, 1, 3), 1e-6f));  // the hand swung up by 90°
  Vertices vertices(2, 3);
  vertices << 1.5f, 0, 0, 0.5f, 0, 0;
  JointIndices joints(2, 1);
  joints << 1, 0;
  const JointWeights weights = JointWeights::Ones(2, 1);
  const Vertices skinned = skin_vertices(vertices, joints, weights, transforms);
  EXPECT_TRUE(skinned.row(0).isApprox(Eigen::RowVector3f(1, 0.5f, 3), 1e-6f));
  EXPECT_TRUE(skinned.row(1).isApprox(Eigen::RowVector3f(0.5f, 0, 3)));
  // Half-and-half blending averages the two transforms (the LBS "candy wrapper" chord).
  JointIndices both(1, 2);
  both << 0, 1;
  JointWeights half(1, 2);
  half << 0.5f, 0.5f;
  const Vertices blended = skin_vertices(vertices.topRows(1), both, half, transforms);
  EXPECT_TRUE(blended.row(0).isApprox(Eigen::RowVector3f(1.25f, 0.25f, 3), 1e-6f));
}

TEST(Lbs, RejectsChildrenBeforeParents) {
  const JointPositions joints = JointPositions::Zero(2, 3);
  EXPECT_ANY_THROW(skinning_transforms(joints, {1, -1}, std::vector<Eigen::Matrix3f>(2, Eigen::Matrix3f::Identity())));
}

}  // namespace
}  // namespace skinpose
