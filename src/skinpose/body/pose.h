#pragma once
/// \file pose.h
/// A pose of a skeleton: one local rotation per joint, in world-aligned joint frames (SMPL's
/// convention: at rest every joint frame has the world's axes), so a joint's world rotation
/// is the product of its ancestors' local rotations and its own.

#include <vector>

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>

#include "skinpose/rig/skeleton.h"

namespace skinpose {

struct Pose {
  /// rotations  [J] local rotation of each joint; the root's is the global orientation
  std::vector<Eigen::Matrix3f> rotations;

  int joint_count() const { return static_cast<int>(rotations.size()); }

  /// The rest pose of J joints: every rotation the identity.
  static Pose rest(int joint_count);
  static Pose rest(const Skeleton& skeleton) { return rest(skeleton.joint_count()); }
};

/// Rotation from Euler angles in degrees, applied X first, then Y, then Z (R = Rz·Ry·Rx).
Eigen::Matrix3f rotation_from_euler_degrees(const Eigen::Vector3f& degrees);

/// The pose (of `skeleton`) mirrored across the x = 0 plane: left and right joints swap, and
/// each rotation becomes M·R·M with M = diag(−1, 1, 1).
Pose mirrored(const Pose& pose, const Skeleton& skeleton);

/// JSON as J axis-angle vectors (radians), SMPL's θ layout.
nlohmann::json pose_to_json(const Pose& pose);
/// Throws InvalidInputError for a count other than `joint_count` or non-finite values.
Pose pose_from_json(const nlohmann::json& json, int joint_count);

}  // namespace skinpose
