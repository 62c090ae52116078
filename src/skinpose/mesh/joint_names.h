#pragma once
/// \file joint_names.h
/// What a joint's name says, the same rules wherever a file's skeleton is read by its names
/// (its axes in orientation.h, its limbs in eval/limb_directions.h).

#include <string>
#include <string_view>
#include <vector>

namespace skinpose {

/// A joint name's words, lower case: "mixamorig:LeftFoot" → {left, foot}, "foot.L" →
/// {foot, l}, "Bip01 L Toe0" → {bip, 01, l, toe, 0}, "lFoot" → {l, foot}.
std::vector<std::string> name_tokens(std::string_view name);

enum class JointSide { none, left, right };

/// The side a name's words give ("l", "left", "r", "right"), the first one found.
JointSide side_of(const std::vector<std::string>& tokens);

}  // namespace skinpose
