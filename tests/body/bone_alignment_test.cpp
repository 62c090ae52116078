#include "skinpose/rig/bone_alignment.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "skinpose/util/error.h"

namespace skinpose {
namespace {

/// A Y-shaped tree: root 0 with children 1 and 2 (which fix its twist), 1 → 3 → 4 a chain.
struct Tree {
  JointPositions joints = (JointPositions(5, 3) << 0, 0, 0, 1, 0, 0, 0, 1, 0, 2, 0, 0, 3, 0, 0).finished();
  std::vector<int> parents = {-1, 0, 0, 1, 3};
};

TEST(BoneAlignment, SameSkeletonGivesIdentities) {
  const Tree tree;
  for (const Eigen::Matrix4f& a : bone_aligning_transforms(tree.joints, tree.joints, tree.parents)) EXPECT_TRUE(a.isIdentity(1e-6f));
}

TEST(BoneAlignment, RecoversARigidTurnOfTheWholeTree) {
  const Tree tree;
  const Eigen::Matrix3f turn = Eigen::AngleAxisf(0.7f, Eigen::Vector3f(1, 2, 3).normalized()).toRotationMatrix();
  const JointPositions turned = (tree.joints * turn.transpose()).eval();
  // The root has two non-parallel bones, so the full rotation (twist included) is fixed.
  const std::vector<Eigen::Matrix3f> rotations = bone_aligning_rotations(tree.joints, turned, tree.parents);
  for (const Eigen::Matrix3f& r : rotations) EXPECT_TRUE(r.isApprox(turn, 1e-5f));
}

TEST(BoneAlignment, PosesTheSourceJointsOntoAReferenceWithTheSameBoneLengths) {
  // The reference is the tree posed by forward kinematics (two joints turned, the root moved).
  const Tree tree;
  std::vector<Eigen::Matrix3f> local(5, Eigen::Matrix3f::Identity());
  local[1] = Eigen::AngleAxisf(0.9f, Eigen::Vector3f::UnitZ()).toRotationMatrix();
  local[3] = Eigen::AngleAxisf(-0.5f, Eigen::Vector3f::UnitY()).toRotationMatrix();
  const Transforms truth = skinning_transforms(tree.joints, tree.parents, local, Eigen::Vector3f(0.1f, 0.2f, 0.3f));
  const JointPositions reference = posed_joints(tree.joints, truth);
  const Transforms fitted = bone_aligning_transforms(tree.joints, reference, tree.parents);
  const JointPositions posed = posed_joints(tree.joints, fitted);
  // The root stays put (the source keeps its place); everything else matches relative to it.
  for (Eigen::Index j = 0; j < 5; ++j) {
    EXPECT_TRUE((posed.row(j) - posed.row(0)).isApprox(reference.row(j) - reference.row(0), 1e-5f)) << j;
  }
}

TEST(BoneAlignment, KeepsTheSourceBoneLengths) {
  const Tree tree;
  JointPositions reference = tree.joints * 2.0f;  // a bigger skeleton in the same pose
  reference.row(4) = Eigen::RowVector3f(5, 1, 0);   // the last bone turned 45° up
  const JointPositions posed = posed_joints(tree.joints, bone_aligning_transforms(tree.joints, reference, tree.parents));
  EXPECT_NEAR((posed.row(4) - posed.row(3)).norm(), 1.0f, 1e-6f);
  EXPECT_TRUE((posed.row(4) - posed.row(3)).normalized().isApprox(Eigen::RowVector3f(1, 1, 0).normalized(), 1e-6f));
}

TEST(BoneAlignment, RejectsMismatchedSkeletons) {
  const Tree tree;
  EXPECT_THROW(bone_aligning_transforms(tree.joints, tree.joints.topRows(4), tree.parents), InvalidInputError);
}

}  // namespace
}  // namespace skinpose
