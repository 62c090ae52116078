#pragma once
/// \file pose_sampler.h
/// Random anatomical poses: per-joint Euler ranges (degrees, world-aligned joint frames,
/// X = character's left, Y = up, Z = front) in the spirit of Yang et al.'s "complicated"
/// sampler, mirrored for the right side; the root stays upright with optional yaw. The
/// human ranges are the default; another skeleton brings its own table.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "skinpose/body/pose.h"
#include "skinpose/util/random.h"

namespace skinpose {

/// Lower and upper Euler angles (degrees) about X, Y, Z of one joint.
struct JointRange {
  Eigen::Vector3f lower = Eigen::Vector3f::Zero();
  Eigen::Vector3f upper = Eigen::Vector3f::Zero();
};

/// The range of a left or centre joint, by name; the right side is mirrored from it.
struct NamedJointRange {
  std::string joint;
  Eigen::Vector3f lower;
  Eigen::Vector3f upper;
};

/// The human skeleton's ranges.
const std::vector<NamedJointRange>& human_joint_ranges();

struct PoseSamplerOptions {
  /// Random rotation of the whole body about the vertical axis, up to ± this many degrees.
  float max_yaw_degrees = 0.0f;
  /// Probability of a calmer pose (every range scaled by 0.35): many real poses are near rest.
  double calm_probability = 0.25;
};

class PoseSampler {
 public:
  /// The human sampler.
  explicit PoseSampler(PoseSamplerOptions options = {});
  /// `left_and_centre` names joints of `skeleton`; joints it leaves out stay at rest.
  /// Throws InvalidInputError for a name the skeleton lacks.
  PoseSampler(const Skeleton& skeleton, const std::vector<NamedJointRange>& left_and_centre, PoseSamplerOptions options = {});

  /// The ranges of every joint [J]; the right side mirrors the left (y and z negated).
  const std::vector<JointRange>& ranges() const { return ranges_; }
  Pose sample(Random& random) const;

 private:
  PoseSamplerOptions options_;
  std::vector<JointRange> ranges_;
};

}  // namespace skinpose
