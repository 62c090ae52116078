#include "skinpose/body/mocap_poses.h"

#include <cstdlib>
#include <filesystem>

#include <Eigen/Geometry>
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "skinpose/rig/skeleton.h"
#include "skinpose/util/error.h"
#include "skinpose/util/random.h"

namespace skinpose {
namespace {

/// A figure's joints in a T-pose (meters, Y up, facing +Z, its left at +X), in the human
/// skeleton's order.
JointPositions t_pose_joints() {
  const Skeleton& s = human_skeleton();
  JointPositions joints(s.joint_count(), 3);
  const auto set = [&](const char* name, float x, float y, float z) { joints.row(s.index(name)) << x, y, z; };
  set("pelvis", 0, 1.0f, 0);
  set("spine1", 0, 1.1f, 0);
  set("spine2", 0, 1.2f, 0);
  set("spine3", 0, 1.35f, 0);
  set("neck", 0, 1.5f, 0);
  set("head", 0, 1.6f, 0.02f);
  for (const float side : {1.0f, -1.0f}) {
    const std::string p = side > 0 ? "left_" : "right_";
    set((p + "hip").c_str(), 0.1f * side, 0.95f, 0);
    set((p + "knee").c_str(), 0.1f * side, 0.5f, 0.01f);
    set((p + "ankle").c_str(), 0.1f * side, 0.08f, 0);
    set((p + "foot").c_str(), 0.1f * side, 0.02f, 0.12f);
    set((p + "collar").c_str(), 0.05f * side, 1.45f, 0);
    set((p + "shoulder").c_str(), 0.18f * side, 1.45f, 0);
    set((p + "elbow").c_str(), 0.45f * side, 1.45f, 0);
    set((p + "wrist").c_str(), 0.7f * side, 1.45f, 0);
    set((p + "hand").c_str(), 0.8f * side, 1.45f, 0);
  }
  return joints;
}

/// Our rest figure: the T-pose with the arms lowered 40° at the shoulders (an A-pose), a
/// little shorter.
JointPositions a_pose_joints() {
  const Skeleton& s = human_skeleton();
  JointPositions joints = t_pose_joints() * 0.9f;
  for (const float side : {1.0f, -1.0f}) {
    const std::string p = side > 0 ? "left_" : "right_";
    const Eigen::Vector3f shoulder = joints.row(s.index(p + "shoulder")).transpose();
    const Eigen::Matrix3f down = Eigen::AngleAxisf(-side * 40.0f * static_cast<float>(EIGEN_PI) / 180.0f, Eigen::Vector3f::UnitZ()).toRotationMatrix();
    for (const char* joint : {"elbow", "wrist", "hand"}) {
      const int j = s.index(p + joint);
      joints.row(j) = (shoulder + down * (joints.row(j).transpose() - shoulder)).transpose();
    }
  }
  return joints;
}

/// A CC_Base clip of the T-pose figure (centimetres; an extra root, CC_Base_Hip, above the
/// pelvis), turned by `facing` about +Y, with frame 0 its T-pose and the given later frames
/// of local rotations per human joint (the root's applied to CC_Base_Pelvis).
BvhClip cc_clip(const std::vector<std::vector<Eigen::Matrix3f>>& frames, float facing_degrees = 0.0f) {
  const Skeleton& s = human_skeleton();
  const JointPositions t = t_pose_joints() * 100.0f;
  const Eigen::Matrix3f facing = Eigen::AngleAxisf(facing_degrees * static_cast<float>(EIGEN_PI) / 180.0f, Eigen::Vector3f::UnitY()).toRotationMatrix();
  BvhClip clip;
  clip.joints.push_back({"CC_Base_Hip", -1, Eigen::Vector3f::Zero(), Eigen::Matrix3f::Identity()});
  for (int j = 0; j < s.joint_count(); ++j) {
    const int parent = s.parent(j);
    const Eigen::Vector3f offset = parent < 0 ? Eigen::Vector3f::Zero() : Eigen::Vector3f((t.row(j) - t.row(parent)).transpose());
    clip.joints.push_back({mocap_pose_bones()[j], parent + 1, offset, Eigen::Matrix3f::Identity()});
  }
  const auto frame_of = [&](const std::vector<Eigen::Matrix3f>& local) {
    std::vector<Eigen::Matrix3f> rotations(clip.joints.size(), Eigen::Matrix3f::Identity());
    rotations[0] = facing;
    for (int j = 0; j < s.joint_count(); ++j) rotations[static_cast<std::size_t>(j) + 1] = local[static_cast<std::size_t>(j)];
    return rotations;
  };
  clip.rotations.push_back(frame_of(std::vector<Eigen::Matrix3f>(static_cast<std::size_t>(s.joint_count()), Eigen::Matrix3f::Identity())));
  for (const auto& frame : frames) clip.rotations.push_back(frame_of(frame));
  return clip;
}

std::vector<Eigen::Matrix3f> world_rotations(const Pose& pose) {
  const Skeleton& s = human_skeleton();
  std::vector<Eigen::Matrix3f> world(pose.rotations.size());
  for (int j = 0; j < s.joint_count(); ++j) world[j] = s.parent(j) < 0 ? pose.rotations[j] : Eigen::Matrix3f(world[s.parent(j)] * pose.rotations[j]);
  return world;
}

Eigen::Vector3f direction(const JointPositions& joints, int from, int to) { return (joints.row(to) - joints.row(from)).transpose().normalized(); }

/// The clip figure's joints in a frame of local rotations (its root unturned).
JointPositions clip_joints(const std::vector<Eigen::Matrix3f>& local) {
  const Skeleton& s = human_skeleton();
  const JointPositions t = t_pose_joints();
  JointPositions out = t;
  std::vector<Eigen::Matrix3f> world(local.size());
  for (int j = 0; j < s.joint_count(); ++j) {
    const int p = s.parent(j);
    world[j] = p < 0 ? local[j] : Eigen::Matrix3f(world[p] * local[j]);
    if (p >= 0) out.row(j) = out.row(p) + (world[p] * (t.row(j) - t.row(p)).transpose()).transpose();
  }
  return out;
}

TEST(MocapPoses, EveryBoneTakesTheClipsDirectionWhateverOurRest) {
  const Skeleton& s = human_skeleton();
  Random random(7);
  std::vector<Eigen::Matrix3f> local(static_cast<std::size_t>(s.joint_count()));
  for (auto& r : local) {
    const Eigen::Vector3f axis(static_cast<float>(random.normal()), static_cast<float>(random.normal()), static_cast<float>(random.normal()));
    r = Eigen::AngleAxisf(static_cast<float>(random.uniform(-0.8, 0.8)), axis.normalized()).toRotationMatrix();
  }
  local[0] = Eigen::Matrix3f::Identity();  // no heading to strip
  for (const float facing : {0.0f, 180.0f, 90.0f}) {
    const std::vector<Pose> poses = mocap_poses_from_clip(cc_clip({local}, facing), a_pose_joints(), "test.bvh");
    ASSERT_EQ(poses.size(), 1u);  // the T-pose is not a pose
    const std::vector<Eigen::Matrix3f> world = world_rotations(poses[0]);
    const JointPositions rest = a_pose_joints(), clip = clip_joints(local);
    for (const char* from_to : {"left_hip left_knee", "right_knee right_ankle", "left_shoulder left_elbow", "right_elbow right_wrist",
                                "left_collar left_shoulder", "spine1 spine2", "neck head", "left_ankle left_foot"}) {
      const std::string names(from_to);
      const int a = s.index(names.substr(0, names.find(' '))), b = s.index(names.substr(names.find(' ') + 1));
      const Eigen::Vector3f ours = world[a] * direction(rest, a, b);
      EXPECT_NEAR((ours - direction(clip, a, b)).norm(), 0.0f, 1e-4f) << from_to << " facing " << facing;
    }
  }
}

TEST(MocapPoses, TheTPoseRaisesOurArmsAndTheHeadingGoes) {
  const Skeleton& s = human_skeleton();
  std::vector<Eigen::Matrix3f> t_pose(static_cast<std::size_t>(s.joint_count()), Eigen::Matrix3f::Identity());
  std::vector<Eigen::Matrix3f> turned = t_pose;
  turned[0] = Eigen::AngleAxisf(1.2f, Eigen::Vector3f::UnitY()).toRotationMatrix();  // the pelvis turns about the vertical
  const std::vector<Pose> poses = mocap_poses_from_clip(cc_clip({t_pose, turned}, 180.0f), a_pose_joints(), "test.bvh");
  ASSERT_EQ(poses.size(), 2u);
  const JointPositions rest = a_pose_joints();
  const int shoulder = s.index("left_shoulder"), elbow = s.index("left_elbow");
  for (const Pose& pose : poses) {
    EXPECT_TRUE(pose.rotations[0].isIdentity(1e-4f));
    const Eigen::Vector3f arm = world_rotations(pose)[shoulder] * direction(rest, shoulder, elbow);
    EXPECT_NEAR((arm - Eigen::Vector3f::UnitX()).norm(), 0.0f, 1e-4f);  // level, to our left
    EXPECT_TRUE(pose.rotations[s.index("left_knee")].isIdentity(1e-4f));
  }
}

TEST(MocapPoses, AClipWithoutTheBonesIsRefusedByName) {
  BvhClip clip = cc_clip({std::vector<Eigen::Matrix3f>(24, Eigen::Matrix3f::Identity())});
  clip.joints[5].name = "Bip01_Calf";
  try {
    (void)mocap_poses_from_clip(clip, a_pose_joints(), "walk.bvh");
    FAIL() << "no error";
  } catch (const InvalidInputError& error) {
    EXPECT_NE(std::string(error.what()).find("walk.bvh"), std::string::npos);
    EXPECT_NE(std::string(error.what()).find(mocap_pose_bones()[4]), std::string::npos);
  }
  EXPECT_THROW(read_mocap_library(std::filesystem::temp_directory_path() / "skinpose_no_such_mocap", a_pose_joints()), IoError);
}

TEST(MocapPoses, TheDataFoldersClipsHoldOutWholeClips) {
  const char* from_environment = std::getenv("SKINPOSE_MOCAP");
  const std::filesystem::path folder = from_environment ? from_environment : SKINPOSE_DEFAULT_MOCAP;
  if (!std::filesystem::is_directory(folder)) GTEST_SKIP() << "motion capture not found at " << folder << " (set SKINPOSE_MOCAP)";
  const MocapLibrary library = read_mocap_library(folder, a_pose_joints());
  EXPECT_EQ(library.tuning_clips.size(), mocap_tuning_clips().size());
  EXPECT_GT(library.training.size(), 10 * library.tuning.size() / 2);
  EXPECT_GT(library.tuning.size(), 100u);
  for (const Pose& pose : library.training) {
    for (const auto& r : pose.rotations) ASSERT_TRUE(r.allFinite() && (r * r.transpose()).isIdentity(1e-4f));
  }
}

}  // namespace
}  // namespace skinpose
