#include "skinpose/body/anatomical_poses.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "skinpose/rig/lbs.h"
#include "skinpose/rig/skeleton.h"
#include "support/test_meshes.h"

namespace skinpose {
namespace {

JointPositions posed(const Pose& pose) {
  const JointPositions joints = test::standing_skeleton();
  const Transforms transforms = skinning_transforms(joints, human_skeleton().joint_parents(), {pose.rotations.begin(), pose.rotations.end()});
  return posed_joints(joints, transforms);
}

float height_of(const JointPositions& joints, const char* name) { return joints(human_skeleton().index(name), 1); }

TEST(AnatomicalPoses, EachClassLooksLikeItsName) {
  Random random(1);
  const auto pose = [&](AnatomicalPose which) { return posed(anatomical_pose(which, /*jitter_degrees=*/0.0f, random)); };
  const JointPositions sitting = pose(AnatomicalPose::sitting);
  // Thighs level: the knees at hip height, in front of the hips.
  EXPECT_NEAR(height_of(sitting, "left_knee"), height_of(sitting, "left_hip"), 0.08f);
  EXPECT_GT(sitting(human_skeleton().index("left_knee"), 2), 0.3f);
  const JointPositions kneeling = pose(AnatomicalPose::kneeling);
  EXPECT_GT(kneeling(human_skeleton().index("left_ankle"), 2), -0.5f);
  EXPECT_LT(kneeling(human_skeleton().index("left_ankle"), 2), -0.2f);  // the shins lie back
  const JointPositions crouching = pose(AnatomicalPose::crouching);
  EXPECT_GT(height_of(crouching, "left_knee"), height_of(crouching, "left_hip"));
  const JointPositions lying = pose(AnatomicalPose::lying);
  EXPECT_NEAR(height_of(lying, "head"), height_of(lying, "pelvis"), 0.1f);
  EXPECT_LT(lying(human_skeleton().index("head"), 2), -0.4f);  // on the back, head towards −Z
  const JointPositions overhead = pose(AnatomicalPose::arms_overhead);
  EXPECT_GT(height_of(overhead, "left_wrist"), height_of(overhead, "head"));
  EXPECT_GT(height_of(overhead, "right_wrist"), height_of(overhead, "head"));
  const JointPositions twisted = pose(AnatomicalPose::twisted_spine);
  const Eigen::Vector3f shoulders = twisted.row(human_skeleton().index("left_shoulder")) - twisted.row(human_skeleton().index("right_shoulder"));
  EXPECT_GT(std::abs(shoulders.z()), 0.15f);  // the shoulder line turned out of the frontal plane
}

TEST(AnatomicalPoses, JitterIsBoundedAndSeeded) {
  Random a(4), b(4);
  const Pose first = anatomical_pose(AnatomicalPose::crouching, 8.0f, a);
  const Pose again = anatomical_pose(AnatomicalPose::crouching, 8.0f, b);
  for (int j = 0; j < human_skeleton().joint_count(); ++j) EXPECT_EQ(first.rotations[j], again.rotations[j]);
  Random c(4);
  const Pose key = anatomical_pose(AnatomicalPose::crouching, 0.0f, c);
  for (int j = 0; j < human_skeleton().joint_count(); ++j) {
    // Three jittered Euler angles of at most 8° each turn a joint by well under 20°.
    const double angle = Eigen::AngleAxisf(key.rotations[j].transpose() * first.rotations[j]).angle();
    EXPECT_LT(angle, 20.0 * EIGEN_PI / 180.0) << human_skeleton().name(j);
  }
  EXPECT_EQ(anatomical_pose_name(AnatomicalPose::twisted_spine), "twisted_spine");
}

}  // namespace
}  // namespace skinpose
