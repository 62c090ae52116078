#include "skinpose/body/mocap_poses.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "skinpose/rig/skeleton.h"
#include "skinpose/mesh/nearest_rotation.h"
#include "skinpose/util/error.h"

namespace skinpose {

namespace {

using Matrix3 = Eigen::Matrix3d;
using Vector3 = Eigen::Vector3d;

/// World rotations and positions of every clip joint in one frame (the root at the origin).
struct ClipFrame {
  std::vector<Matrix3> rotations;
  std::vector<Vector3> positions;
};

ClipFrame forward_kinematics(const BvhClip& clip, std::size_t frame) {
  ClipFrame out;
  out.rotations.resize(clip.joints.size());
  out.positions.resize(clip.joints.size());
  for (std::size_t j = 0; j < clip.joints.size(); ++j) {
    const Matrix3 local = clip.rotations[frame][j].cast<double>();
    const int parent = clip.joints[j].parent;
    if (parent < 0) {
      out.rotations[j] = local;
      out.positions[j] = Vector3::Zero();
    } else {
      out.rotations[j] = out.rotations[parent] * local;
      out.positions[j] = out.positions[parent] + out.rotations[parent] * clip.joints[j].offset.cast<double>();
    }
  }
  return out;
}

/// The rotation about +Y that turns `from` onto `to`, both taken level.
Matrix3 heading_between(const Vector3& from, const Vector3& to) {
  const double angle = std::atan2(to.x(), to.z()) - std::atan2(from.x(), from.z());
  return Eigen::AngleAxisd(angle, Vector3::UnitY()).toRotationMatrix();
}

/// The one child whose direction a joint's bone has, or −1 (none, or several: the pelvis and
/// the chest turn as wholes).
std::vector<int> bone_children(const Skeleton& skeleton) {
  std::vector<int> child(static_cast<std::size_t>(skeleton.joint_count()), -1), count(child.size(), 0);
  for (int j = 1; j < skeleton.joint_count(); ++j) {
    const int parent = skeleton.parent(j);
    child[parent] = j;
    ++count[parent];
  }
  for (std::size_t j = 0; j < child.size(); ++j) {
    if (count[j] != 1) child[j] = -1;
  }
  return child;
}

}  // namespace

const std::vector<std::string>& mocap_pose_bones() {
  static const std::vector<std::string> bones = {
      "CC_Base_Pelvis",     "CC_Base_L_Thigh",    "CC_Base_R_Thigh",    "CC_Base_Waist",       "CC_Base_L_Calf",      "CC_Base_R_Calf",
      "CC_Base_Spine01",    "CC_Base_L_Foot",     "CC_Base_R_Foot",     "CC_Base_Spine02",     "CC_Base_L_ToeBase",   "CC_Base_R_ToeBase",
      "CC_Base_NeckTwist01", "CC_Base_L_Clavicle", "CC_Base_R_Clavicle", "CC_Base_Head",        "CC_Base_L_Upperarm",  "CC_Base_R_Upperarm",
      "CC_Base_L_Forearm",  "CC_Base_R_Forearm",  "CC_Base_L_Hand",     "CC_Base_R_Hand",      "CC_Base_L_Mid1",      "CC_Base_R_Mid1"};
  return bones;
}

std::vector<Pose> mocap_poses_from_clip(const BvhClip& clip, const JointPositions& rest_joints, const std::string& source) {
  const Skeleton& skeleton = human_skeleton();
  const int joint_count = skeleton.joint_count();
  if (rest_joints.rows() != joint_count) {
    throw InvalidInputError(fmt::format("{}: {} rest joints for the {}-joint human skeleton", source, rest_joints.rows(), joint_count));
  }
  std::map<std::string, std::size_t> index;
  for (std::size_t j = 0; j < clip.joints.size(); ++j) index.emplace(clip.joints[j].name, j);
  std::vector<std::size_t> bone(static_cast<std::size_t>(joint_count));
  for (int j = 0; j < joint_count; ++j) {
    const auto found = index.find(mocap_pose_bones()[j]);
    if (found == index.end()) throw InvalidInputError(fmt::format("{}: no joint '{}' (not a CC_Base clip?)", source, mocap_pose_bones()[j]));
    bone[j] = found->second;
  }
  if (clip.rotations.size() < 2) throw InvalidInputError(fmt::format("{}: a clip needs its T-pose and at least one frame", source));

  // The T-pose, turned to face our +Z: the level direction from its right thigh to its left
  // one is turned onto ours.
  const ClipFrame t_pose = forward_kinematics(clip, 0);
  const Vector3 our_left = (rest_joints.row(skeleton.index("left_hip")) - rest_joints.row(skeleton.index("right_hip"))).transpose().cast<double>();
  const Vector3 clip_left = t_pose.positions[bone[skeleton.index("left_hip")]] - t_pose.positions[bone[skeleton.index("right_hip")]];
  const Matrix3 facing = heading_between(clip_left, our_left);
  // Per joint, the turn of our rest bone onto the clip's T-pose bone; a bone without one
  // direction (the pelvis, the chest) takes none, one without a child its parent's.
  const std::vector<int> child = bone_children(skeleton);
  std::vector<Matrix3> to_t_pose(static_cast<std::size_t>(joint_count), Matrix3::Identity());
  for (int j = 0; j < joint_count; ++j) {
    const int c = child[j];
    if (c < 0) {
      const bool leaf = std::none_of(skeleton.joint_parents().begin(), skeleton.joint_parents().end(), [&](int p) { return p == j; });
      if (leaf && j > 0) to_t_pose[j] = to_t_pose[skeleton.parent(j)];
      continue;
    }
    const Vector3 ours = (rest_joints.row(c) - rest_joints.row(j)).transpose().cast<double>();
    const Vector3 theirs = facing * (t_pose.positions[bone[c]] - t_pose.positions[bone[j]]);
    if (ours.norm() < 1e-9 || theirs.norm() < 1e-9) continue;
    to_t_pose[j] = Eigen::Quaterniond::FromTwoVectors(ours, theirs).toRotationMatrix();
  }

  std::vector<Pose> poses;
  poses.reserve(clip.rotations.size() - 1);
  std::vector<Matrix3> world(static_cast<std::size_t>(joint_count));
  for (std::size_t f = 1; f < clip.rotations.size(); ++f) {
    const ClipFrame frame = forward_kinematics(clip, f);
    for (int j = 0; j < joint_count; ++j) {
      const Matrix3 since_t_pose = frame.rotations[bone[j]] * t_pose.rotations[bone[j]].transpose();
      world[j] = facing * since_t_pose * facing.transpose() * to_t_pose[j];
    }
    // The pelvis loses its heading (about +Y) and keeps its tilt; every other joint keeps its
    // rotation relative to its parent.
    const Vector3 forward = world[0] * Vector3::UnitZ();
    const Vector3 heading = std::hypot(forward.x(), forward.z()) > 1e-3 ? forward : Vector3(world[0] * Vector3::UnitY());
    const Matrix3 level = heading_between(heading, Vector3::UnitZ());
    Pose pose = Pose::rest(skeleton);
    pose.rotations[0] = nearest_rotation(level * world[0]).cast<float>();
    for (int j = 1; j < joint_count; ++j) {
      pose.rotations[j] = nearest_rotation(world[skeleton.parent(j)].transpose() * world[j]).cast<float>();
    }
    poses.push_back(std::move(pose));
  }
  return poses;
}

const std::vector<std::string>& mocap_tuning_clips() {
  static const std::vector<std::string> clips = {"001_08", "002_08", "003_02", "005_15", "006_15", "007_12"};
  return clips;
}

std::filesystem::path default_mocap_directory() {
  const char* from_environment = std::getenv("SKINPOSE_MOCAP");
  if (from_environment != nullptr && *from_environment != '\0') return from_environment;
  return std::filesystem::path("..") / "shared" / "data" / "mocap";
}

MocapLibrary read_mocap_library(const std::filesystem::path& directory, const JointPositions& rest_joints) {
  if (!std::filesystem::is_directory(directory)) {
    throw IoError(fmt::format("{}: no such folder (motion capture; set --mocap DIR or SKINPOSE_MOCAP)", directory.string()));
  }
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(directory)) {
    if (entry.is_regular_file() && entry.path().extension() == ".bvh") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) throw IoError(fmt::format("{}: no .bvh clips", directory.string()));
  MocapLibrary library;
  const std::vector<std::string>& held_out = mocap_tuning_clips();
  for (const auto& path : files) {
    const std::string stem = path.stem().string();
    std::vector<Pose> poses = mocap_poses_from_clip(read_bvh_clip(path), rest_joints, path.string());
    const bool tuning = std::find(held_out.begin(), held_out.end(), stem) != held_out.end();
    if (tuning) library.tuning_clips.push_back(stem);
    std::vector<Pose>& into = tuning ? library.tuning : library.training;
    into.insert(into.end(), std::make_move_iterator(poses.begin()), std::make_move_iterator(poses.end()));
    ++library.clip_count;
  }
  return library;
}

}  // namespace skinpose
