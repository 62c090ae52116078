#pragma once
/// \file quadruped_poses.h
/// Poses of the quadruped skeleton within joint limits: random poses, the walk, trot, canter
/// and gallop cycles at any phase, lying (on the chest or the side), sitting and rearing,
/// each with the head, the tail and the mouth moving on top. Angles follow the skeleton's
/// world-aligned joint frames: +X rotation swings a limb's far end backwards (a bending
/// knee or carpus), lowers the neck and head, and opens the jaw.

#include <string>

#include "skinpose/body/pose.h"
#include "skinpose/body/pose_sampler.h"
#include "skinpose/util/random.h"

namespace skinpose {

/// The joint limits of the random poses (left and centre joints; the right side mirrors).
const std::vector<NamedJointRange>& quadruped_joint_ranges();

enum class Gait { walk, trot, canter, gallop };
/// The gait at `phase` in [0, 1): each leg in stance (sweeping back) or swing (folded,
/// coming forward) by its own phase offset.
Pose gait_pose(Gait gait, double phase);

/// A pose of the class drawn at random, named in `source`. Training draws random poses
/// (25 %), walk, trot and canter (35 %), and lying, lying on its side, sitting and rearing
/// (40 %: a body on its side or rearing is where transfer fails most), jittered by 7°;
/// `held_out` (the test protocol) draws the gallop (60 %), which training never sees, or the
/// static classes jittered by 10°.
Pose sample_quadruped_pose(Random& random, bool held_out, std::string* source);

}  // namespace skinpose
