#include "skinpose/rig/human_bones.h"

#include <gtest/gtest.h>

#include "skinpose/rig/skeleton.h"
#include "support/test_meshes.h"

namespace skinpose {
namespace {

/// A skin of named bones at `origins` (one row a bone), vertex i bound wholly to bone
/// `bound[i]`, the vertices at `points`.
Mesh skinned(const std::vector<std::string>& names, const std::vector<int>& parents, const Eigen::MatrixXf& origins, const std::vector<int>& bound,
             const Eigen::MatrixXf& points) {
  Mesh mesh;
  mesh.vertices = points;
  Skin skin;
  skin.joint_names = names;
  skin.joint_parents = parents;
  for (Eigen::Index b = 0; b < origins.rows(); ++b) {
    Eigen::Matrix4f inverse_bind = Eigen::Matrix4f::Identity();
    inverse_bind.block<3, 1>(0, 3) = -origins.row(b).transpose();
    skin.inverse_bind_matrices.push_back(inverse_bind);
  }
  skin.vertex_joints = JointIndices::Zero(static_cast<Eigen::Index>(bound.size()), 2);
  skin.vertex_weights = JointWeights::Zero(static_cast<Eigen::Index>(bound.size()), 2);
  for (std::size_t v = 0; v < bound.size(); ++v) skin.vertex_joints(static_cast<Eigen::Index>(v), 0) = bound[v], skin.vertex_weights(static_cast<Eigen::Index>(v), 0) = 1;
  mesh.skin = skin;
  return mesh;
}

int joint(std::string_view name) { return human_skeleton().index(name); }

TEST(HumanBones, OurOwnSkeletonReadsAsItself) {
  const Mesh body = test::skinned_ellipsoid_body();
  const std::optional<HumanBones> bones = human_bones(*body.skin);
  ASSERT_TRUE(bones);
  for (int j = 0; j < kHumanJointCount; ++j) {
    EXPECT_EQ(bones->bone_of_joint[static_cast<std::size_t>(j)], j) << human_skeleton().name(j);
    EXPECT_EQ(bones->joint_of_bone[static_cast<std::size_t>(j)], j) << human_skeleton().name(j);
  }
  const Rig rig = *human_rig(body, *bones);
  EXPECT_TRUE(rig.joints.isApprox(test::standing_skeleton(), 1e-6f));
  for (Eigen::Index v = 0; v < body.vertices.rows(); ++v) {
    ASSERT_EQ(rig.vertex_joints(v, 0), body.skin->vertex_joints(v, 0));
    ASSERT_FLOAT_EQ(rig.vertex_weights(v, 0), 1.0f);
  }
  EXPECT_NO_THROW(validate_rig(rig, "rig"));
}

/// Mixamo's names: three spine bones, the feet's toes, fingers, a prop on the hand and an
/// unnamed root above the hips.
TEST(HumanBones, MixamoNamesMapOntoOurJointsAndPropsFollowTheirParents) {
  const std::vector<std::string> names = {
      "Armature",              "mixamorig:Hips",        "mixamorig:Spine",      "mixamorig:Spine1",      "mixamorig:Spine2",
      "mixamorig:Neck",        "mixamorig:Head",        "mixamorig:HeadTop_End", "mixamorig:LeftShoulder", "mixamorig:LeftArm",
      "mixamorig:LeftForeArm", "mixamorig:LeftHand",    "mixamorig:LeftHandIndex1", "Sword",              "mixamorig:RightShoulder",
      "mixamorig:RightArm",    "mixamorig:RightForeArm", "mixamorig:RightHand", "mixamorig:LeftUpLeg",   "mixamorig:LeftLeg",
      "mixamorig:LeftFoot",    "mixamorig:LeftToeBase", "mixamorig:RightUpLeg", "mixamorig:RightLeg",    "mixamorig:RightFoot"};
  const std::vector<int> parents = {-1, 0, 1, 2, 3, 4, 5, 6, 4, 8, 9, 10, 11, 11, 4, 14, 15, 16, 1, 18, 19, 20, 1, 22, 23};
  Eigen::MatrixXf origins = Eigen::MatrixXf::Zero(25, 3);
  origins.row(1) << 0, 1.0f, 0;
  for (int b = 2; b <= 6; ++b) origins.row(b) << 0, 1.0f + 0.1f * static_cast<float>(b - 1), 0;
  origins.row(7) << 0, 1.8f, 0;
  for (const float side : {1.0f, -1.0f}) {
    const int collar = side > 0 ? 8 : 14, hip = side > 0 ? 18 : 22;
    origins.row(collar) << side * 0.05f, 1.4f, 0;
    origins.row(collar + 1) << side * 0.2f, 1.4f, 0;
    origins.row(collar + 2) << side * 0.45f, 1.4f, 0;
    origins.row(collar + 3) << side * 0.7f, 1.4f, 0;
    origins.row(hip) << side * 0.1f, 0.95f, 0;
    origins.row(hip + 1) << side * 0.1f, 0.5f, 0;
    origins.row(hip + 2) << side * 0.1f, 0.1f, 0;
  }
  origins.row(12) << 0.8f, 1.4f, 0;
  origins.row(13) << 0.75f, 1.4f, 0.1f;
  origins.row(21) << 0.1f, 0.0f, 0.12f;
  // One vertex a bone, at its origin, and a toe tip ahead of the right foot.
  std::vector<int> bound;
  Eigen::MatrixXf points(26, 3);
  for (int b = 0; b < 25; ++b) bound.push_back(b), points.row(b) = origins.row(b);
  bound.push_back(24), points.row(25) << -0.1f, 0.0f, 0.2f;
  const Mesh mesh = skinned(names, parents, origins, bound, points);
  const std::optional<HumanBones> bones = human_bones(*mesh.skin);
  ASSERT_TRUE(bones);
  const std::vector<std::pair<std::string, int>> expected = {
      {"pelvis", 1},       {"spine1", 2},        {"spine2", 3},          {"spine3", 4},          {"neck", 5},          {"head", 6},
      {"left_collar", 8},  {"left_shoulder", 9}, {"left_elbow", 10},     {"left_wrist", 11},     {"left_hand", 12},    {"right_collar", 14},
      {"right_shoulder", 15}, {"right_elbow", 16}, {"right_wrist", 17}, {"left_hip", 18},      {"left_knee", 19},    {"left_ankle", 20},
      {"left_foot", 21},   {"right_hip", 22},    {"right_knee", 23},     {"right_ankle", 24},    {"right_hand", -1},   {"right_foot", -1}};
  for (const auto& [name, bone] : expected) EXPECT_EQ(bones->bone_of_joint[static_cast<std::size_t>(joint(name))], bone) << name;
  EXPECT_EQ(bones->joint_of_bone[13], joint("left_wrist"));  // the sword moves with the hand
  EXPECT_EQ(bones->joint_of_bone[7], joint("head"));         // the head's end
  EXPECT_EQ(bones->joint_of_bone[0], joint("pelvis"));       // the unnamed root
  const Rig rig = *human_rig(mesh, *bones);
  EXPECT_NO_THROW(validate_rig(rig, "rig"));
  // The hand the right arm lacks is past its wrist; the right foot's ball on the way to its toes.
  EXPECT_TRUE(rig.joints.row(joint("right_hand")).isApprox(Eigen::RowVector3f(-0.8f, 1.4f, 0), 1e-5f));
  EXPECT_TRUE(rig.joints.row(joint("right_foot")).isApprox(Eigen::RowVector3f(-0.1f, 0.1f - 0.65f * 0.1f, 0.65f * 0.2f), 1e-5f));
  EXPECT_EQ(rig.vertex_joints(13, 0), joint("left_wrist"));
}

/// 0 A.D.'s biped: "hip" is the pelvis, "shoulder_L" the collar, "leg_L" below "thigh_L" the
/// shin; two spine bones leave spine2 between them.
TEST(HumanBones, ZeroAdBipedNamesPlaceTheMissingSpineJointBetweenItsNeighbours) {
  const std::vector<std::string> names = {"hip",     "spine",   "chest",  "neck",   "head",    "shoulder_L", "arm_L",  "forearm_L", "hand_L",
                                          "shield",  "shoulder_R", "arm_R", "forearm_R", "hand_R", "thigh_L", "leg_L", "foot_L",    "thigh_R",
                                          "leg_R",   "foot_R"};
  const std::vector<int> parents = {-1, 0, 1, 2, 3, 2, 5, 6, 7, 7, 2, 10, 11, 12, 0, 14, 15, 0, 17, 18};
  Eigen::MatrixXf origins = Eigen::MatrixXf::Zero(20, 3);
  origins.row(0) << 0, 1.0f, 0;
  origins.row(1) << 0, 1.1f, 0;
  origins.row(2) << 0, 1.3f, 0;
  origins.row(3) << 0, 1.5f, 0;
  origins.row(4) << 0, 1.6f, 0;
  const Mesh mesh = skinned(names, parents, origins, {9}, Eigen::MatrixXf::Zero(1, 3));
  const std::optional<HumanBones> bones = human_bones(*mesh.skin);
  ASSERT_TRUE(bones);
  EXPECT_EQ(bones->bone_of_joint[static_cast<std::size_t>(joint("pelvis"))], 0);
  EXPECT_EQ(bones->bone_of_joint[static_cast<std::size_t>(joint("spine1"))], 1);
  EXPECT_EQ(bones->bone_of_joint[static_cast<std::size_t>(joint("spine2"))], -1);
  EXPECT_EQ(bones->bone_of_joint[static_cast<std::size_t>(joint("spine3"))], 2);
  EXPECT_EQ(bones->bone_of_joint[static_cast<std::size_t>(joint("left_collar"))], 5);
  EXPECT_EQ(bones->bone_of_joint[static_cast<std::size_t>(joint("left_knee"))], 15);
  EXPECT_EQ(bones->joint_of_bone[9], joint("left_elbow"));  // the shield rides the forearm
  const Rig rig = *human_rig(mesh, *bones);
  EXPECT_TRUE(rig.joints.row(joint("spine2")).isApprox(Eigen::RowVector3f(0, 1.2f, 0), 1e-5f));
}

/// BCN_Epileptic.X names no head: its neck is a chain (Root_Neck_T, Root_Neck_H, Neck) and its
/// face hangs from the last, which is then the head.
TEST(HumanBones, WithoutAHeadBoneTheDeepestOfAChainOfNecksIsTheHead) {
  const std::vector<std::string> names = {"B_Root_Pelvis_L", "B_Hip_Left",    "B_Hip_Right", "B_Spine1", "B_UpperArm_Left", "B_UpperArm_Right",
                                          "B_Root_Neck_T",   "B_Root_Neck_H", "B_Neck",      "B_Eye_Left", "B_Jaw"};
  const std::vector<int> parents = {-1, 0, 0, 0, 3, 3, 3, 6, 7, 8, 8};
  const Mesh mesh = skinned(names, parents, Eigen::MatrixXf::Zero(11, 3), {0}, Eigen::MatrixXf::Zero(1, 3));
  const std::optional<HumanBones> bones = human_bones(*mesh.skin);
  ASSERT_TRUE(bones);
  EXPECT_EQ(bones->bone_of_joint[static_cast<std::size_t>(joint("neck"))], 6);
  EXPECT_EQ(bones->bone_of_joint[static_cast<std::size_t>(joint("head"))], 8);
  EXPECT_EQ(bones->joint_of_bone[7], joint("neck"));
  EXPECT_EQ(bones->joint_of_bone[9], joint("head"));  // the face follows the head
  EXPECT_EQ(bones->joint_of_bone[10], joint("head"));
}

/// minetest's player: a trunk named Body, whole arms and legs of one bone each. Their elbows,
/// wrists, knees and ankles go along them; their weights stay whole.
TEST(HumanBones, AFigureOfWholeArmsAndLegsGetsItsJointsAlongThem) {
  const std::vector<std::string> names = {"Body", "Head", "Arm_Left", "Arm_Right", "Leg_Right", "Leg_Left"};
  const std::vector<int> parents = {-1, 0, 0, 0, 0, 0};
  Eigen::MatrixXf origins(6, 3);
  origins << 0, 0.9f, 0, 0, 1.5f, 0, 0.2f, 1.4f, 0, -0.2f, 1.4f, 0, -0.1f, 0.9f, 0, 0.1f, 0.9f, 0;
  // Each bone's vertex at its origin, and each limb's tip: the arms hang, the legs reach the ground.
  Eigen::MatrixXf points(10, 3);
  points << origins, 0.2f, 0.8f, 0, -0.2f, 0.8f, 0, -0.1f, 0, 0, 0.1f, 0, 0;
  const Mesh mesh = skinned(names, parents, origins, {0, 1, 2, 3, 4, 5, 2, 3, 4, 5}, points);
  const std::optional<HumanBones> bones = human_bones(*mesh.skin);
  ASSERT_TRUE(bones);
  EXPECT_EQ(bones->bone_of_joint[static_cast<std::size_t>(joint("pelvis"))], 0);  // the root both legs hang from
  EXPECT_EQ(bones->bone_of_joint[static_cast<std::size_t>(joint("left_elbow"))], -1);
  const std::optional<Rig> rig = human_rig(mesh, *bones);
  ASSERT_TRUE(rig);
  EXPECT_NO_THROW(validate_rig(*rig, "rig"));
  EXPECT_TRUE(rig->joints.row(joint("left_elbow")).isApprox(Eigen::RowVector3f(0.2f, 1.4f - 0.45f * 0.6f, 0), 1e-5f));
  EXPECT_TRUE(rig->joints.row(joint("left_wrist")).isApprox(Eigen::RowVector3f(0.2f, 1.4f - 0.8f * 0.6f, 0), 1e-5f));
  EXPECT_TRUE(rig->joints.row(joint("right_knee")).isApprox(Eigen::RowVector3f(-0.1f, 0.9f - 0.48f * 0.9f, 0), 1e-5f));
  EXPECT_EQ(rig->vertex_joints(6, 0), joint("left_shoulder"));  // the arm's tip moves with the whole arm
  // A whole limb that binds no vertex cannot be placed.
  Mesh armless = mesh;
  armless.skin->vertex_joints(6, 0) = 0;
  armless.skin->vertex_joints(2, 0) = 0;
  EXPECT_FALSE(human_rig(armless, *human_bones(*armless.skin)));
}

TEST(HumanBones, ASkeletonWithoutAHeadOrArmsOrABrokenOneIsNotRead) {
  Skin headless = *test::skinned_ellipsoid_body().skin;
  headless.joint_names[static_cast<std::size_t>(joint("head"))] = "hat";
  headless.joint_names[static_cast<std::size_t>(joint("neck"))] = "scarf";
  EXPECT_FALSE(human_bones(headless));
  Skin legs;
  legs.joint_names = {"hips", "thigh_L", "thigh_R", "head"};
  legs.joint_parents = {-1, 0, 0, 0};
  legs.inverse_bind_matrices.assign(4, Eigen::Matrix4f::Identity());
  EXPECT_FALSE(human_bones(legs));
  EXPECT_FALSE(human_rig(Mesh{}));
  // A skin whose tree points past its bones, or whose weights miss vertices, is not read.
  Skin broken = *test::skinned_ellipsoid_body().skin;
  broken.joint_parents[5] = 99;
  EXPECT_FALSE(human_bones(broken));
  Mesh short_skin = test::skinned_ellipsoid_body();
  short_skin.vertices.conservativeResize(short_skin.vertices.rows() + 1, Eigen::NoChange);
  EXPECT_FALSE(human_rig(short_skin));
}

}  // namespace
}  // namespace skinpose
