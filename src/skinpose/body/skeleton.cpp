#include "skinpose/body/skeleton.h"

#include <fmt/format.h>

#include "skinpose/util/error.h"

namespace skinpose {

const std::array<std::string_view, kJointCount>& skeleton_joint_names() {
  static constexpr std::array<std::string_view, kJointCount> names = {
      "pelvis",      "left_hip",       "right_hip",      "spine1",      "left_knee",   "right_knee",
      "spine2",      "left_ankle",     "right_ankle",    "spine3",      "left_foot",   "right_foot",
      "neck",        "left_collar",    "right_collar",   "head",        "left_shoulder", "right_shoulder",
      "left_elbow",  "right_elbow",    "left_wrist",     "right_wrist", "left_hand",   "right_hand"};
  return names;
}

const std::array<int, kJointCount>& skeleton_joint_parents() {
  static constexpr std::array<int, kJointCount> parents = {-1, 0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 8,
                                                          9, 9, 9, 12, 13, 14, 16, 17, 18, 19, 20, 21};
  return parents;
}

int mirrored_joint(int joint) {
  const std::string_view name = skeleton_joint_names().at(static_cast<std::size_t>(joint));
  if (name.starts_with("left_")) return skeleton_joint_index(fmt::format("right_{}", name.substr(5)));
  if (name.starts_with("right_")) return skeleton_joint_index(fmt::format("left_{}", name.substr(6)));
  return joint;
}

int skeleton_joint_index(std::string_view name) {
  const auto& names = skeleton_joint_names();
  for (int j = 0; j < kJointCount; ++j) {
    if (names[j] == name) return j;
  }
  throw InvalidInputError(fmt::format("unknown joint '{}'", name));
}

std::vector<std::string> skeleton_joint_name_list() {
  return {skeleton_joint_names().begin(), skeleton_joint_names().end()};
}

std::vector<int> skeleton_joint_parent_list() {
  return {skeleton_joint_parents().begin(), skeleton_joint_parents().end()};
}

}  // namespace skinpose
