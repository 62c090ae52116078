#pragma once
/// \file pose.h
/// A pose of the 24-joint skeleton: one local rotation per joint, in world-aligned joint
/// frames (SMPL's convention: at rest every joint frame has the world's axes), so a joint's
/// world rotation is the product of its ancestors' local rotations and its own.

#include <array>

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>

#include "skinpose/body/skeleton.h"

namespace skinpose {

struct Pose {
  /// rotations  [24] local rotation of each joint; the pelvis's is the global orientation
  std::array<Eigen::Matrix3f, kJointCount> rotations;

  /// The rest pose: every rotation the identity.
  static Pose rest();
};

/// Rotation from Euler angles in degrees, applied X first, then Y, then Z (R = Rz·Ry·Rx).
Eigen::Matrix3f rotation_from_euler_degrees(const Eigen::Vector3f& degrees);

/// The pose mirrored across the x = 0 plane: left and right joints swap, and each rotation
/// becomes M·R·M with M = diag(−1, 1, 1).
Pose mirrored(const Pose& pose);

/// JSON as 24 axis-angle vectors (radians), SMPL's θ layout.
nlohmann::json pose_to_json(const Pose& pose);
/// Throws InvalidInputError for a wrong count or non-finite values.
Pose pose_from_json(const nlohmann::json& json);

}  // namespace skinpose
