#pragma once
/// \file mocap_poses.h
/// Motion-capture clips (BVH on Reallusion's CC_Base skeleton, as in the data folder's
/// `mocap/`) as poses of the 24-joint human skeleton. Each clip's first frame is a T-pose:
/// a joint takes its bone's world rotation since that T-pose, applied after the rotation that
/// turns our rest bone onto the clip's T-pose bone, so the clip's own rest (its offsets, its
/// local axes) never has to agree with ours. The pelvis keeps its tilt and loses its heading
/// (the pair generator turns every body itself); the root translation is dropped.

#include <filesystem>
#include <string>
#include <vector>

#include "skinpose/body/bvh.h"
#include "skinpose/body/pose.h"
#include "skinpose/mesh/mesh.h"

namespace skinpose {

/// The CC_Base bone whose motion each of the 24 joints follows, in the skeleton's order.
const std::vector<std::string>& mocap_pose_bones();

/// Every frame of `clip` after its first (the T-pose) as a pose of the human skeleton with
/// rest joints `rest_joints` [24,3] (Y up, facing +Z). Throws InvalidInputError naming
/// `source` when the clip lacks one of mocap_pose_bones().
std::vector<Pose> mocap_poses_from_clip(const BvhClip& clip, const JointPositions& rest_joints, const std::string& source);

/// The clips of a mocap folder, split into the poses training draws and those it never
/// sees (whole clips held out for tuning).
struct MocapLibrary {
  std::vector<Pose> training;
  std::vector<Pose> tuning;
  std::vector<std::string> tuning_clips;  ///< file stems held out
  int clip_count = 0;
};

/// The clips held out of training for tuning: the last trial of each subject.
const std::vector<std::string>& mocap_tuning_clips();

/// `$SKINPOSE_MOCAP` when set, else `../shared/data/mocap`.
std::filesystem::path default_mocap_directory();

/// Every `*.bvh` under `directory` (in name order), retargeted onto `rest_joints`. Throws
/// IoError for a missing folder or one without clips, ParseError for a malformed clip.
MocapLibrary read_mocap_library(const std::filesystem::path& directory, const JointPositions& rest_joints);

}  // namespace skinpose
