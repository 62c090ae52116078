#include "skinpose/body/pose_sampler.h"

namespace skinpose {

// Left and centre joints: (lower xyz, upper xyz) in degrees. Signs in the world frame:
//   hip   x < 0 swings the leg forward (flexion), z > 0 abducts the left leg;
//   knee  x > 0 bends the shin back;  spine/neck/head x > 0 leans forward;
//   shoulder (A-pose rest, arm 45° down) z > 0 raises the left arm, y < 0 swings it forward;
//   elbow y < 0 folds the left forearm forward.
const std::vector<NamedJointRange>& human_joint_ranges() {
  static const std::vector<NamedJointRange> ranges = {
    {"spine1", {-15, -20, -12}, {30, 20, 12}},
    {"spine2", {-10, -15, -10}, {20, 15, 10}},
    {"spine3", {-10, -15, -10}, {15, 15, 10}},
    {"neck", {-20, -30, -15}, {30, 30, 15}},
    {"head", {-20, -35, -15}, {25, 35, 15}},
    {"left_hip", {-100, -30, -15}, {40, 30, 40}},
    {"left_knee", {-5, -5, -3}, {130, 5, 3}},
    {"left_ankle", {-30, -15, -15}, {35, 15, 15}},
    {"left_foot", {-15, 0, 0}, {25, 0, 0}},
    {"left_collar", {-10, -15, -10}, {10, 15, 20}},
    {"left_shoulder", {-60, -100, -50}, {60, 40, 110}},
    {"left_elbow", {-20, -130, -15}, {20, 0, 15}},
    {"left_wrist", {-40, -40, -50}, {40, 40, 50}},
    {"left_hand", {-10, -10, -40}, {10, 10, 15}},
  };
  return ranges;
}

PoseSampler::PoseSampler(PoseSamplerOptions options) : PoseSampler(human_skeleton(), human_joint_ranges(), options) {}

PoseSampler::PoseSampler(const Skeleton& skeleton, const std::vector<NamedJointRange>& left_and_centre, PoseSamplerOptions options)
    : options_(options), ranges_(static_cast<std::size_t>(skeleton.joint_count())) {
  for (const NamedJointRange& range : left_and_centre) {
    const int joint = skeleton.index(range.joint);
    ranges_[joint] = {range.lower, range.upper};
    const int mirror = skeleton.mirrored(joint);
    if (mirror != joint) {
      // Mirroring across x = 0 keeps x rotations and negates y and z (so swaps the bounds).
      ranges_[mirror].lower = Eigen::Vector3f(range.lower.x(), -range.upper.y(), -range.upper.z());
      ranges_[mirror].upper = Eigen::Vector3f(range.upper.x(), -range.lower.y(), -range.lower.z());
    }
  }
}

Pose PoseSampler::sample(Random& random) const {
  const float scale = random.chance(options_.calm_probability) ? 0.35f : 1.0f;
  Pose pose = Pose::rest(static_cast<int>(ranges_.size()));
  for (int j = 1; j < pose.joint_count(); ++j) {
    Eigen::Vector3f angles;
    for (int axis = 0; axis < 3; ++axis) {
      angles[axis] = scale * static_cast<float>(random.uniform(ranges_[j].lower[axis], ranges_[j].upper[axis]));
    }
    pose.rotations[j] = rotation_from_euler_degrees(angles);
  }
  const float yaw = static_cast<float>(random.uniform(-1.0, 1.0)) * options_.max_yaw_degrees;
  pose.rotations[0] = rotation_from_euler_degrees({0.0f, yaw, 0.0f});
  return pose;
}

}  // namespace skinpose
