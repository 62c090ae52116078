#include "skinpose/infer/body_plan.h"

#include <gtest/gtest.h>

#include "skinpose/body/quadruped_skeleton.h"
#include "skinpose/util/error.h"

namespace skinpose {
namespace {

Mesh with_joints(std::vector<std::string> names) {
  Mesh mesh;
  Skin skin;
  skin.joint_names = std::move(names);
  mesh.skin = skin;
  return mesh;
}

TEST(BodyPlan, JointNamesTellBipedsFromFourLeggedAnimals) {
  const auto plan = [](std::vector<std::string> names) { return body_plan_from_names(*with_joints(std::move(names)).skin); };
  EXPECT_EQ(plan({"Hips", "Spine", "mixamorig:LeftHand", "mixamorig:LeftHandThumb1"})->plan, BodyPlan::biped);
  // 0 A.D.'s horse names its front legs like arms, down to a hand, and ends them in hooves.
  EXPECT_EQ(plan({"root", "l_upperarm", "l_forearm", "l_hand", "l_hoof", "tail"})->plan, BodyPlan::quadruped);
  EXPECT_FALSE(plan({"Hips", "LeftHand", "RightHand"}).has_value());  // hands alone: animals have them too
  const auto horse = plan({"root", "Tail_01", "front_leg.L", "hind_leg.L", "head"});
  ASSERT_TRUE(horse.has_value());
  EXPECT_EQ(horse->plan, BodyPlan::quadruped);
  EXPECT_EQ(horse->evidence, "Tail_01, front_leg.L, hind_leg.L");
  EXPECT_EQ(plan(quadruped_skeleton().joint_names())->plan, BodyPlan::quadruped);
  EXPECT_FALSE(plan({"Bone", "Bone.001"}).has_value());                          // says nothing
  EXPECT_FALSE(plan({"tail", "hind_leg.L", "Bip01 L Finger0"}).has_value());    // says both
  EXPECT_FALSE(plan({"tail", "spine", "head"}).has_value());                     // a tail alone is no animal
}

TEST(BodyPlan, AModelsPlanSetsTheUnitsAndTheFrontItsBodiesReadBy) {
  FrameOptions given;
  given.detect_axes = true;
  const FrameOptions animal = with_body_plan(given, NetworkConfig::standard(quadruped_skeleton()));
  EXPECT_EQ(animal.stance, Stance::four_legged);
  EXPECT_EQ(animal.body_sizes.high_area, kQuadrupedSizes.high_area);
  EXPECT_TRUE(animal.detect_axes);  // the rest as given
  const FrameOptions person = with_body_plan(animal, NetworkConfig::standard());
  EXPECT_EQ(person.stance, Stance::upright);
  EXPECT_EQ(person.body_sizes.high_area, kHumanSizes.high_area);
}

TEST(BodyPlan, AModelRefusesAMeshOfTheOtherPlanAndTakesTheRest) {
  const NetworkConfig human = NetworkConfig::standard(), animal = NetworkConfig::standard(quadruped_skeleton());
  const Mesh horse = with_joints({"Tail_01", "front_leg.L", "hind_leg.L"}), person = with_joints({"LeftHand", "LeftHandThumb1"});
  try {
    require_body_plan(horse, human, "horse.glb");
    FAIL() << "accepted";
  } catch (const InvalidInputError& error) {
    EXPECT_EQ(std::string(error.what()),
              "horse.glb: its skeleton is a four-legged animal's (Tail_01, front_leg.L, hind_leg.L); the model rigs bipeds (human (24 joints))");
  }
  EXPECT_THROW(require_body_plan(person, animal, "person.glb"), InvalidInputError);
  EXPECT_NO_THROW(require_body_plan(horse, animal, "horse.glb"));
  EXPECT_NO_THROW(require_body_plan(person, human, "person.glb"));
  EXPECT_NO_THROW(require_body_plan(Mesh{}, animal, "plain.obj"));  // no skin: nothing to tell
}

}  // namespace
}  // namespace skinpose
