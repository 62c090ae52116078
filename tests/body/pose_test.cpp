#include "skinpose/body/pose.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "skinpose/body/pose_sampler.h"
#include "skinpose/util/error.h"

namespace skinpose {
namespace {

TEST(Pose, EulerAppliesXThenYThenZ) {
  const Eigen::Matrix3f r = rotation_from_euler_degrees({90, 0, 90});
  // X first takes +Y to +Z; Z then leaves +Z alone.
  EXPECT_TRUE((r * Eigen::Vector3f::UnitY()).isApprox(Eigen::Vector3f::UnitZ(), 1e-6f));
  // X leaves +X alone; Z then takes it to +Y.
  EXPECT_TRUE((r * Eigen::Vector3f::UnitX()).isApprox(Eigen::Vector3f::UnitY(), 1e-6f));
}

TEST(Pose, JsonRoundTripsAsAxisAngle) {
  Random random(3);
  const Pose pose = PoseSampler().sample(random);
  const nlohmann::json json = pose_to_json(pose);
  ASSERT_EQ(json.size(), 24u);
  const Pose back = pose_from_json(json, human_skeleton().joint_count());
  for (int j = 0; j < human_skeleton().joint_count(); ++j) EXPECT_TRUE(back.rotations[j].isApprox(pose.rotations[j], 1e-5f)) << j;
  EXPECT_THROW(pose_from_json(nlohmann::json::array({1, 2}), human_skeleton().joint_count()), InvalidInputError);
}

TEST(Pose, MirrorSwapsSidesAndIsAnInvolution) {
  Pose pose = Pose::rest(human_skeleton());
  const int left_elbow = human_skeleton().index("left_elbow");
  pose.rotations[left_elbow] = rotation_from_euler_degrees({0, -90, 0});
  const Pose flipped = mirrored(pose, human_skeleton());
  EXPECT_TRUE(flipped.rotations[left_elbow].isIdentity());
  EXPECT_TRUE(flipped.rotations[human_skeleton().mirrored(left_elbow)].isApprox(rotation_from_euler_degrees({0, 90, 0})));
  const Pose twice = mirrored(flipped, human_skeleton());
  for (int j = 0; j < human_skeleton().joint_count(); ++j) EXPECT_TRUE(twice.rotations[j].isApprox(pose.rotations[j]));
}

TEST(PoseSampler, RangesMirrorAndSamplesAreDeterministic) {
  const PoseSampler sampler;
  const int left_hip = human_skeleton().index("left_hip");
  const JointRange& left = sampler.ranges()[left_hip];
  const JointRange& right = sampler.ranges()[human_skeleton().mirrored(left_hip)];
  EXPECT_EQ(right.lower.x(), left.lower.x());
  EXPECT_EQ(right.lower.z(), -left.upper.z());
  EXPECT_EQ(right.upper.y(), -left.lower.y());
  Random a(11), b(11);
  const Pose first = sampler.sample(a), second = sampler.sample(b);
  for (int j = 0; j < human_skeleton().joint_count(); ++j) EXPECT_EQ(first.rotations[j], second.rotations[j]);
  EXPECT_TRUE(first.rotations[0].isIdentity(1e-6f));  // upright, no yaw by default
}

TEST(PoseSampler, KneesOnlyBendBackward) {
  const PoseSampler sampler;
  Random random(5);
  const int knee = human_skeleton().index("left_knee");
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3f shin = sampler.sample(random).rotations[knee] * Eigen::Vector3f(0, -1, 0);
    EXPECT_LT(shin.z(), 0.1f);  // the foot goes back (−Z), never far forward
  }
}

}  // namespace
}  // namespace skinpose
