#include "skinpose/infer/readings.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "skinpose/rig/skeleton.h"

namespace skinpose {
namespace {

/// A rig of the human skeleton whose hips and shoulders lie along `left` (left minus
/// right), every other joint at the origin.
NetworkRig rig_with_left(const Eigen::Vector3f& left) {
  const Skeleton& s = human_skeleton();
  NetworkRig rig;
  rig.joints = JointPositions::Zero(s.joint_count(), 3);
  for (const char* side : {"left_", "right_"}) {
    const float sign = std::string(side) == "left_" ? 1.0f : -1.0f;
    rig.joints.row(s.index(std::string(side) + "hip")) = (0.1f * sign * left + Eigen::Vector3f(0, 1, 0)).transpose();
    rig.joints.row(s.index(std::string(side) + "shoulder")) = (0.2f * sign * left + Eigen::Vector3f(0, 1.5f, 0)).transpose();
  }
  return rig;
}

TEST(Readings, TheFacingTurnBringsTheRigsLeftOntoPlusX) {
  for (const float degrees : {0.0f, 37.0f, 90.0f, -120.0f, 180.0f}) {
    const float radians = degrees * static_cast<float>(EIGEN_PI) / 180.0f;
    const Eigen::Vector3f left(std::cos(radians), 0.1f, std::sin(radians));  // a little out of level
    const std::optional<Eigen::Matrix3f> turn = facing_turn(rig_with_left(left), human_skeleton());
    ASSERT_TRUE(turn) << degrees;
    const Eigen::Vector3f turned = *turn * left;
    EXPECT_NEAR(turned.z(), 0.0f, 1e-5f) << degrees;
    EXPECT_GT(turned.x(), 0.9f) << degrees;
    EXPECT_TRUE((*turn * Eigen::Vector3f::UnitY()).isApprox(Eigen::Vector3f::UnitY(), 1e-5f));  // about the vertical
  }
  EXPECT_FALSE(facing_turn(rig_with_left(Eigen::Vector3f(0.1f, 1.0f, 0.0f)), human_skeleton()));  // lying on its side: no heading
}

TEST(Readings, AMeshIsReadFacingTheFrontAndTurnedRoundButNeverTwiceAsRead) {
  // Facing the front already: only turned round.
  std::vector<Eigen::Matrix3f> turns = reading_turns(rig_with_left(Eigen::Vector3f::UnitX()), human_skeleton());
  ASSERT_EQ(turns.size(), 1u);
  EXPECT_NEAR(std::abs(turn_degrees(turns[0])), 180.0, 1e-3);
  // Read facing away: turned round is the facing turn, and the other is as read.
  turns = reading_turns(rig_with_left(-Eigen::Vector3f::UnitX()), human_skeleton());
  ASSERT_EQ(turns.size(), 1u);
  EXPECT_NEAR(std::abs(turn_degrees(turns[0])), 180.0, 1e-3);
  // Facing sideways: both.
  turns = reading_turns(rig_with_left(Eigen::Vector3f::UnitZ()), human_skeleton());
  ASSERT_EQ(turns.size(), 2u);
  EXPECT_NEAR(turn_degrees(turns[0]), 90.0, 1e-3);
  EXPECT_NEAR(turn_degrees(turns[1]), -90.0, 1e-3);
}

TEST(Readings, ARigWithinFortyFiveDegreesOfTheFrontFacesIt) {
  const auto at = [](float degrees) {
    const float radians = degrees * static_cast<float>(EIGEN_PI) / 180.0f;
    return rig_with_left(Eigen::Vector3f(std::cos(radians), 0.0f, std::sin(radians)));
  };
  EXPECT_TRUE(faces_the_front(at(0.0f), human_skeleton()));
  EXPECT_TRUE(faces_the_front(at(40.0f), human_skeleton()));
  EXPECT_TRUE(faces_the_front(at(-40.0f), human_skeleton()));
  EXPECT_FALSE(faces_the_front(at(60.0f), human_skeleton()));
  EXPECT_FALSE(faces_the_front(at(180.0f), human_skeleton()));  // read facing away
  EXPECT_FALSE(faces_the_front(rig_with_left(Eigen::Vector3f(0.1f, 1.0f, 0.0f)), human_skeleton()));  // no heading to trust
}

TEST(Readings, TurnsAreDescribedInOneWord) {
  EXPECT_EQ(describe_turn(Eigen::Matrix3f::Identity()), "as read");
  EXPECT_EQ(describe_turn(Eigen::AngleAxisf(0.5f * static_cast<float>(EIGEN_PI), Eigen::Vector3f::UnitY()).toRotationMatrix()), "turned 90°");
  EXPECT_EQ(describe_turn(Eigen::AngleAxisf(0.5f * static_cast<float>(EIGEN_PI), Eigen::Vector3f::UnitZ()).toRotationMatrix()), "rolled 90°");
}

}  // namespace
}  // namespace skinpose
