#include "skinpose/rig/skeleton.h"

#include <set>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "skinpose/util/error.h"
#include "skinpose/util/json_file.h"

namespace skinpose {

Skeleton::Skeleton(std::string family, std::vector<std::string> joint_names, std::vector<int> joint_parents)
    : family_(std::move(family)), joint_names_(std::move(joint_names)), joint_parents_(std::move(joint_parents)) {
  if (joint_names_.empty() || joint_names_.size() != joint_parents_.size()) {
    throw InvalidInputError(fmt::format("{} skeleton: {} joint names but {} parents", family_, joint_names_.size(), joint_parents_.size()));
  }
  std::set<std::string_view> seen;
  for (std::size_t j = 0; j < joint_names_.size(); ++j) {
    if (!seen.insert(joint_names_[j]).second) throw InvalidInputError(fmt::format("{} skeleton: joint '{}' appears twice", family_, joint_names_[j]));
    const int parent = joint_parents_[j];
    if (parent < -1 || parent >= static_cast<int>(j) || (j > 0 && parent < 0)) {
      throw InvalidInputError(fmt::format("{} skeleton: joint '{}' has parent {}; the root comes first and parents precede children", family_,
                                          joint_names_[j], parent));
    }
  }
  mirror_.resize(joint_names_.size());
  for (int j = 0; j < joint_count(); ++j) {
    const std::string_view name = joint_names_[static_cast<std::size_t>(j)];
    std::optional<int> other;
    if (name.starts_with("left_")) other = find(fmt::format("right_{}", name.substr(5)));
    if (name.starts_with("right_")) other = find(fmt::format("left_{}", name.substr(6)));
    mirror_[static_cast<std::size_t>(j)] = other.value_or(j);
  }
}

std::optional<int> Skeleton::find(std::string_view name) const {
  for (int j = 0; j < joint_count(); ++j) {
    if (joint_names_[static_cast<std::size_t>(j)] == name) return j;
  }
  return std::nullopt;
}

int Skeleton::index(std::string_view name) const {
  if (const std::optional<int> joint = find(name)) return *joint;
  throw InvalidInputError(fmt::format("the {} skeleton has no joint '{}'", family_, name));
}

bool Skeleton::operator==(const Skeleton& other) const {
  return family_ == other.family_ && joint_names_ == other.joint_names_ && joint_parents_ == other.joint_parents_;
}

const Skeleton& human_skeleton() {
  static const Skeleton skeleton("human",
                                 {"pelvis",      "left_hip",      "right_hip",      "spine1",      "left_knee",   "right_knee",
                                  "spine2",      "left_ankle",    "right_ankle",    "spine3",      "left_foot",   "right_foot",
                                  "neck",        "left_collar",   "right_collar",   "head",        "left_shoulder", "right_shoulder",
                                  "left_elbow",  "right_elbow",   "left_wrist",     "right_wrist", "left_hand",   "right_hand"},
                                 {-1, 0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 9, 9, 12, 13, 14, 16, 17, 18, 19, 20, 21});
  return skeleton;
}

nlohmann::json skeleton_to_json(const Skeleton& skeleton) {
  return {{"family", skeleton.family()}, {"joint_names", skeleton.joint_names()}, {"joint_parents", skeleton.joint_parents()}};
}

Skeleton skeleton_from_json(const nlohmann::json& json) {
  try {
    return Skeleton(json.at("family").get<std::string>(), json.at("joint_names").get<std::vector<std::string>>(),
                    json_ints(json.at("joint_parents")));
  } catch (const nlohmann::json::exception& error) {
    throw InvalidInputError(fmt::format("skeleton: {}", error.what()));
  }
}

std::string skeleton_description(const Skeleton& skeleton) {
  return fmt::format("{} ({} joints)", skeleton.family(), skeleton.joint_count());
}

}  // namespace skinpose
