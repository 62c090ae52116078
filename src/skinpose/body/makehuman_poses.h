#pragma once
/// \file makehuman_poses.h
/// MakeHuman's BVH poses on the 24-joint skeleton. MakeHuman reads a BVH joint's rotation
/// channels as the bone's local rotation P_b in its rest frame (Y along the bone, Z from
/// the rotation plane), G_b = G_parent · Rest_parent⁻¹ · Rest_b · P_b. Each of the 24 joints
/// takes the world rotation G_b · Rest_b⁻¹ of one representative MakeHuman bone, and its
/// local rotation is its parent's world rotation undone. The pelvis keeps only its heading,
/// so every library pose stands upright (docs/design.md §4).

#include <string>
#include <vector>

#include "skinpose/body/bvh.h"
#include "skinpose/body/makehuman_data.h"
#include "skinpose/body/pose.h"

namespace skinpose {

/// The bone whose motion each of the 24 joints follows.
const std::vector<std::string>& makehuman_pose_bones();

/// `frame` applied to the MakeHuman skeleton of `data` (rest frames from the unmorphed base
/// mesh; bones the BVH does not name stay at rest; the root translation is dropped).
Pose makehuman_pose_from_bvh(const MakeHumanData& data, const BvhFrame& frame);

/// Every pose file of the data folder, converted, in file-name order.
std::vector<Pose> makehuman_pose_library(const MakeHumanData& data);

}  // namespace skinpose
