#pragma once
/// \file anatomical_poses.h
/// Extreme anatomical poses that neither the sampler's ranges nor the BVH library reach:
/// sitting, kneeling, crouching, lying, arms overhead, a twisted spine. Each class is a key
/// pose (left and centre joints, mirrored to the right) that a draw jitters per joint and
/// mirrors half of the time.

#include <string_view>

#include "skinpose/body/pose.h"
#include "skinpose/util/random.h"

namespace skinpose {

enum class AnatomicalPose { sitting, kneeling, crouching, lying, arms_overhead, twisted_spine };
inline constexpr int kAnatomicalPoseCount = 6;

std::string_view anatomical_pose_name(AnatomicalPose pose);

/// The class's key pose, every joint's Euler angles jittered uniformly by ± `jitter_degrees`.
Pose anatomical_pose(AnatomicalPose pose, float jitter_degrees, Random& random);

}  // namespace skinpose
