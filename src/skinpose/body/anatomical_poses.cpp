#include "skinpose/body/anatomical_poses.h"

#include <array>
#include <vector>

#include "skinpose/rig/skeleton.h"

namespace skinpose {

namespace {

/// One joint's Euler angles (degrees, the sampler's world-aligned frames and signs: hip
/// x < 0 flexes, knee x > 0 bends back, shoulder z > 0 raises the left arm from the A-pose,
/// elbow y < 0 folds the left forearm forward, spine x > 0 leans forward).
struct JointAngles {
  const char* joint;
  float x, y, z;
};

struct KeyPose {
  AnatomicalPose pose;
  const char* name;
  std::vector<JointAngles> angles;  // left and centre joints; the right side mirrors them
};

const std::array<KeyPose, kAnatomicalPoseCount>& key_poses() {
  static const std::array<KeyPose, kAnatomicalPoseCount> poses = {{
      {AnatomicalPose::sitting, "sitting",
       {{"left_hip", -90, 0, 8}, {"left_knee", 90, 0, 0}, {"left_ankle", -5, 0, 0}, {"spine1", 8, 0, 0},
        {"left_shoulder", 0, -30, -5}, {"left_elbow", 0, -45, 0}}},
      {AnatomicalPose::kneeling, "kneeling",
       {{"left_hip", -8, 0, 5}, {"left_knee", 125, 0, 0}, {"left_ankle", 40, 0, 0}, {"spine1", 5, 0, 0}, {"left_shoulder", 0, -10, -5},
        {"left_elbow", 0, -20, 0}}},
      {AnatomicalPose::crouching, "crouching",
       {{"left_hip", -120, 0, 18}, {"left_knee", 140, 0, 0}, {"left_ankle", -25, 0, 0}, {"spine1", 25, 0, 0}, {"spine2", 15, 0, 0},
        {"neck", -20, 0, 0}, {"left_shoulder", 0, -60, -10}, {"left_elbow", 0, -60, 0}}},
      {AnatomicalPose::lying, "lying",
       {{"pelvis", -90, 0, 0}, {"left_hip", -10, 0, 10}, {"left_knee", 15, 0, 0}, {"left_ankle", 30, 0, 0}, {"left_shoulder", 0, 0, -25},
        {"left_elbow", 0, -15, 0}, {"head", 10, 0, 0}}},
      {AnatomicalPose::arms_overhead, "arms_overhead",
       {{"left_shoulder", 0, 0, 135}, {"left_collar", 0, 0, 15}, {"left_elbow", 0, -15, 0}, {"left_wrist", 0, 0, 10}, {"spine1", -8, 0, 0},
        {"head", -10, 0, 0}}},
      {AnatomicalPose::twisted_spine, "twisted_spine",
       {{"spine1", 0, 25, 0}, {"spine2", 0, 25, 0}, {"spine3", 0, 20, 0}, {"neck", 0, 20, 0}, {"left_shoulder", 0, -40, 30},
        {"left_elbow", 0, -70, 0}, {"left_hip", -20, 0, 5}}},
  }};
  return poses;
}

}  // namespace

std::string_view anatomical_pose_name(AnatomicalPose pose) { return key_poses()[static_cast<std::size_t>(pose)].name; }

Pose anatomical_pose(AnatomicalPose pose, float jitter_degrees, Random& random) {
  const Skeleton& skeleton = human_skeleton();
  std::vector<Eigen::Vector3f> angles(static_cast<std::size_t>(skeleton.joint_count()), Eigen::Vector3f::Zero());
  for (const JointAngles& entry : key_poses()[static_cast<std::size_t>(pose)].angles) {
    const int joint = skeleton.index(entry.joint);
    angles[joint] = {entry.x, entry.y, entry.z};
    const int mirror = skeleton.mirrored(joint);
    if (mirror != joint) angles[mirror] = {entry.x, -entry.y, -entry.z};  // across x = 0: y and z flip
  }
  Pose result = Pose::rest(skeleton);
  for (int j = 0; j < skeleton.joint_count(); ++j) {
    Eigen::Vector3f jittered = angles[j];
    for (int axis = 0; axis < 3; ++axis) jittered[axis] += static_cast<float>(random.uniform(-1.0, 1.0)) * jitter_degrees;
    result.rotations[j] = rotation_from_euler_degrees(jittered);
  }
  return random.chance(0.5) ? mirrored(result, skeleton) : result;
}

}  // namespace skinpose
