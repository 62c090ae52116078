#pragma once
/// \file facing.h
/// Which way a body faces: as read, or turned around. The networks were trained on bodies
/// within ±45° of facing +Z. Shown a body that faces away, the rigging net rigs it as a
/// front-facing one, mirrored: left for right, toes behind the ankles, knees bending
/// forwards. Such a rig poses the source wrongly everywhere (docs/inference.md, "Facing").
/// So each mesh is rigged both ways, in one batch, and keeps the turn whose rig is the more
/// plausible body: toes ahead of the ankles, the feet's surface reaching forwards of them,
/// knees that bend backwards and elbows that bend forwards. A mesh is turned only on clear
/// evidence (kFacingTurnMargin): a wrong turn costs far more than a missed one. Even so a
/// front-facing body in an unusual pose is sometimes turned, so it is opt-in
/// (FrameOptions::detect_facing, `--detect-facing`).

#include <string>
#include <vector>

#include "skinpose/forward/pose_networks.h"
#include "skinpose/infer/prepared_mesh.h"

namespace skinpose {

/// The rigging net's output for each mesh (one batch: equal network vertex counts); a mesh
/// with a skeleton rig gets that, as read. With `detect_facing`, the others are rigged turned around too, and those whose turned rig is
/// the more plausible are turned (frame, welded and network mesh) and get that rig.
std::vector<NetworkRig> rig_facing_forward(PoseNetworks& networks, const std::vector<PreparedMesh*>& meshes, bool detect_facing);

/// How plausibly the rig's body faces +Z (the networks' front), per side (the rig's left,
/// then right): for each leg its toes' direction, its knee's bend and its foot's reach, for
/// each arm its elbow's bend, each over its typical size. `found` is false for a skeleton
/// without the named hips, knees, ankles, feet, shoulders, elbows and wrists.
struct FacingCues {
  double legs[2] = {0, 0}, arms[2] = {0, 0};
  bool found = false;
};
FacingCues facing_cues(const NetworkInput& mesh, const NetworkRig& rig, const std::vector<std::string>& joint_names);

/// Whether the rig of the mesh turned round is the more plausible, clearly: the evidence
/// (as read minus turned, summed) is below −kFacingTurnMargin and each leg on its own agrees.
bool faces_away(const FacingCues& as_read, const FacingCues& turned);

/// On 64 native and 60 generated tuning pairs (each mesh also turned round), this margin
/// turned no mesh that faced the front and missed 10 of 134 that faced away.
inline constexpr double kFacingTurnMargin = 6.0;

}  // namespace skinpose
