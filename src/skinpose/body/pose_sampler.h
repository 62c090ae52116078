#pragma once
/// \file pose_sampler.h
/// Random anatomical poses: per-joint Euler ranges (degrees, world-aligned joint frames,
/// X = character's left, Y = up, Z = front) in the spirit of Yang et al.'s "complicated"
/// sampler, mirrored for the right side; the pelvis stays upright with optional yaw.

#include <array>

#include <Eigen/Core>

#include "skinpose/body/pose.h"
#include "skinpose/util/random.h"

namespace skinpose {

/// Lower and upper Euler angles (degrees) about X, Y, Z of one joint.
struct JointRange {
  Eigen::Vector3f lower = Eigen::Vector3f::Zero();
  Eigen::Vector3f upper = Eigen::Vector3f::Zero();
};

struct PoseSamplerOptions {
  /// Random rotation of the whole body about the vertical axis, up to ± this many degrees.
  float max_yaw_degrees = 0.0f;
  /// Probability of a calmer pose (every range scaled by 0.35): many real poses are near rest.
  double calm_probability = 0.25;
};

class PoseSampler {
 public:
  explicit PoseSampler(PoseSamplerOptions options = {});

  /// The ranges of every joint; the right side mirrors the left (y and z negated).
  const std::array<JointRange, kJointCount>& ranges() const { return ranges_; }
  Pose sample(Random& random) const;

 private:
  PoseSamplerOptions options_;
  std::array<JointRange, kJointCount> ranges_;
};

}  // namespace skinpose
