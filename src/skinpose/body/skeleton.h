#pragma once
/// \file skeleton.h
/// The fixed 24-joint skeleton every skinpose body, rig and network uses: SMPL's joints in
/// SMPL's order (DESIGN §3). "left" is the character's left, +X when facing +Z.

#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace skinpose {

inline constexpr int kJointCount = 24;

/// joint_names  [24] e.g. "pelvis", "left_hip", … "right_hand"
const std::array<std::string_view, kJointCount>& skeleton_joint_names();
/// joint_parents  [24], -1 for the pelvis; every parent precedes its children
const std::array<int, kJointCount>& skeleton_joint_parents();
/// The joint on the other side (left_hip ↔ right_hip); centre joints map to themselves.
int mirrored_joint(int joint);
/// Index of a joint by name; throws InvalidInputError for an unknown name.
int skeleton_joint_index(std::string_view name);

/// The names and parents as vectors, as Rig and the model config store them.
std::vector<std::string> skeleton_joint_name_list();
std::vector<int> skeleton_joint_parent_list();

}  // namespace skinpose
