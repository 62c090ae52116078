#include "skinpose/eval/limb_directions.h"

#include <cmath>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "skinpose/util/error.h"
#include "support/expect_error.h"

namespace skinpose {
namespace {

/// A skin of named joints (parents as given) and no vertices: what joint_limbs reads.
Skin named(const std::vector<std::string>& names, const std::vector<int>& parents) {
  Skin skin;
  skin.joint_names = names;
  skin.joint_parents = parents;
  skin.inverse_bind_matrices.assign(names.size(), Eigen::Matrix4f::Identity());
  return skin;
}

std::vector<std::optional<Limb>> limbs_of(const std::vector<std::string>& names, const std::vector<int>& parents) {
  return joint_limbs(named(names, parents));
}

TEST(LimbDirections, JointNamesOfEachConventionGiveTheirLimbs) {
  using L = Limb;
  const std::optional<Limb> none;
  // Mixamo: LeftArm is the upper arm, LeftLeg the shin below LeftUpLeg; the shoulder is none.
  EXPECT_EQ(limbs_of({"mixamorig:Hips", "mixamorig:Spine", "mixamorig:LeftShoulder", "mixamorig:LeftArm", "mixamorig:LeftForeArm", "mixamorig:LeftHand",
                      "mixamorig:LeftUpLeg", "mixamorig:LeftLeg", "mixamorig:LeftFoot", "mixamorig:Neck", "mixamorig:Head"},
                     {-1, 0, 1, 2, 3, 4, 0, 6, 7, 1, 9}),
            (std::vector<std::optional<Limb>>{none, L::spine, none, L::left_upper_arm, L::left_forearm, none, L::left_thigh, L::left_shin, none, L::head,
                                              L::head}));
  // minetest: whole arms and legs, the trunk named Body.
  EXPECT_EQ(limbs_of({"Body", "Head", "Arm_Left", "Arm_Right", "Leg_Right", "Leg_Left"}, {-1, 0, 0, 0, 0, 0}),
            (std::vector<std::optional<Limb>>{L::spine, L::head, L::left_upper_arm, L::right_upper_arm, L::right_thigh, L::left_thigh}));
  // 0 A.D.: leg_L below thigh_L is the shin; a knee helper at the root is none.
  EXPECT_EQ(limbs_of({"hip", "thigh_L", "leg_L", "foot_L", "knee_L", "chest", "neck", "head", "helmet"}, {-1, 0, 1, 2, -1, 0, 5, 6, 7}),
            (std::vector<std::optional<Limb>>{none, L::left_thigh, L::left_shin, none, none, L::spine, L::head, L::head, L::head}));
  // BCN_Epileptic.X: the hip with a side is the thigh, the knee below it the shin; the face
  // joints below the head are the head's, whatever their side.
  EXPECT_EQ(limbs_of({"B_Root_Pelvis_L", "B_Hip_Right", "B_Knee_Right", "B_UpperArm_Left", "B_ForeArm_Left", "B_Neck", "B_Eye_Left"},
                     {-1, 0, 1, -1, 3, -1, 5}),
            (std::vector<std::optional<Limb>>{none, L::right_thigh, L::right_shin, L::left_upper_arm, L::left_forearm, L::head, L::head}));
  // Unreal's: lowerarm and calf; an arm without a side is no limb.
  EXPECT_EQ(limbs_of({"upperarm_l", "lowerarm_l", "thigh_r", "calf_r", "arm"}, {-1, 0, -1, 2, -1}),
            (std::vector<std::optional<Limb>>{L::left_upper_arm, L::left_forearm, L::right_thigh, L::right_shin, none}));
  // A cycle in the parents does not hang the walk.
  EXPECT_EQ(limbs_of({"Spine", "Neck"}, {1, 0}).size(), 2u);
}

/// A trunk box on "Spine" (joint at the origin) and a left-arm box on "Arm_Left" (joint at
/// the shoulder, (0.2, 1.4, 0)), reaching along +X.
Mesh trunk_and_arm() {
  Mesh mesh;
  mesh.vertices.resize(16, 3);
  int v = 0;
  for (int corner = 0; corner < 8; ++corner) {
    const float x = corner & 1 ? 0.15f : -0.15f, y = corner & 2 ? 1.5f : 0.0f, z = corner & 4 ? 0.1f : -0.1f;
    mesh.vertices.row(v++) << x, y, z;
  }
  for (int corner = 0; corner < 8; ++corner) {
    const float x = corner & 1 ? 0.8f : 0.2f, y = corner & 2 ? 1.45f : 1.35f, z = corner & 4 ? 0.05f : -0.05f;
    mesh.vertices.row(v++) << x, y, z;
  }
  Skin skin = named({"Spine", "Arm_Left"}, {-1, 0});
  skin.inverse_bind_matrices[1] = Eigen::Matrix4f(Eigen::Affine3f(Eigen::Translation3f(-0.2f, -1.4f, 0)).matrix());
  skin.vertex_joints = JointIndices::Zero(16, 1);
  skin.vertex_weights = JointWeights::Ones(16, 1);
  for (int i = 8; i < 16; ++i) skin.vertex_joints(i, 0) = 1;
  mesh.skin = skin;
  return mesh;
}

TEST(LimbDirections, ALimbTurnedAboutItsJointPointsWhereTheTurnTakesIt) {
  const Mesh rest = trunk_and_arm();
  const LimbBindings limbs = bind_limbs(rest, "box.glb");
  const LimbBinding& arm = limbs[static_cast<std::size_t>(Limb::left_upper_arm)];
  ASSERT_EQ(arm.vertices.size(), 8u);
  EXPECT_TRUE(arm.rest_direction.isApprox(Eigen::Vector3d::UnitX(), 1e-6)) << arm.rest_direction.transpose();
  EXPECT_EQ(limbs[static_cast<std::size_t>(Limb::spine)].vertices.size(), 8u);
  EXPECT_TRUE(limbs[static_cast<std::size_t>(Limb::head)].vertices.empty());

  // The arm lowered by 40° about the shoulder, and the whole body then moved: a pose.
  Vertices posed = rest.vertices;
  const Eigen::Vector3f shoulder(0.2f, 1.4f, 0);
  const Eigen::Matrix3f lower = Eigen::AngleAxisf(-40.0f * static_cast<float>(M_PI) / 180.0f, Eigen::Vector3f::UnitZ()).toRotationMatrix();
  for (int v = 8; v < 16; ++v) posed.row(v) = (lower * (posed.row(v).transpose() - shoulder) + shoulder).transpose();
  posed.rowwise() += Eigen::RowVector3f(3, 0, -2);
  const LimbDirections at_rest = limb_directions(limbs, rest.vertices, rest.vertices);
  const LimbDirections lowered = limb_directions(limbs, rest.vertices, posed);
  ASSERT_TRUE(lowered[static_cast<std::size_t>(Limb::left_upper_arm)].has_value());
  EXPECT_TRUE(lowered[static_cast<std::size_t>(Limb::left_upper_arm)]->isApprox(lower.cast<double>() * Eigen::Vector3d::UnitX(), 1e-5));
  // The spine did not turn, the arm turned 40°: a mean of 20° over the two limbs they share.
  const LimbAgreement agreement = limb_agreement(at_rest, lowered);
  EXPECT_EQ(agreement.limbs, 2);
  EXPECT_NEAR(agreement.degrees, 20.0, 1e-3);
  // Turned into another frame alike, the two agree as well as before.
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(1.0, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  EXPECT_NEAR(limb_agreement(rotated(at_rest, turn), rotated(lowered, turn)).degrees, 20.0, 1e-3);
}

TEST(LimbDirections, AMeshWithoutASkinIsAOneLineError) {
  Mesh mesh = trunk_and_arm();
  mesh.skin.reset();
  EXPECT_EQ(test::error_message<InvalidInputError>([&] { bind_limbs(mesh, "robot.obj"); }), "robot.obj: has no skin to find its limbs by");
}

}  // namespace
}  // namespace skinpose
