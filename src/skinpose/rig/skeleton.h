#pragma once
/// \file skeleton.h
/// A skeleton as data: joint names, parents, left/right pairs and the family of bodies it
/// belongs to. It comes with the body model, is written into the model file, and sizes the
/// networks. Every skeleton shares the rest conventions of docs/design.md §3: meters, Y up, the body
/// facing +Z (a quadruped's head towards +Z), the character's left at +X; a joint's frame
/// at rest has the world's axes.
///
/// The human skeleton (SMPL's joints in SMPL's order) is the default; body/quadruped_body.h
/// defines the procedural quadruped's, and SMAL files bring their own tree.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace skinpose {

class Skeleton {
 public:
  /// Throws InvalidInputError (message starts with `family`) for an empty or unequal name and
  /// parent list, a repeated name, or a parent that does not precede its child. Joints named
  /// `left_X` and `right_X` are each other's mirror; every other joint is its own.
  Skeleton(std::string family, std::vector<std::string> joint_names, std::vector<int> joint_parents);

  /// "human", "quadruped", "smal": model files record it, so a mismatch can be refused.
  const std::string& family() const { return family_; }
  const std::vector<std::string>& joint_names() const { return joint_names_; }
  /// [J], −1 for the root; every parent precedes its children
  const std::vector<int>& joint_parents() const { return joint_parents_; }
  int joint_count() const { return static_cast<int>(joint_names_.size()); }
  int parent(int joint) const { return joint_parents_.at(static_cast<std::size_t>(joint)); }
  const std::string& name(int joint) const { return joint_names_.at(static_cast<std::size_t>(joint)); }

  /// The joint on the other side (left_hip ↔ right_hip); centre joints map to themselves.
  int mirrored(int joint) const { return mirror_.at(static_cast<std::size_t>(joint)); }
  /// Index of a joint by name; throws InvalidInputError for an unknown name.
  int index(std::string_view name) const;
  std::optional<int> find(std::string_view name) const;

  /// Same family, names and parents.
  bool operator==(const Skeleton& other) const;

 private:
  std::string family_;
  std::vector<std::string> joint_names_;
  std::vector<int> joint_parents_;
  std::vector<int> mirror_;
};

/// The 24-joint human skeleton every shipped human model uses (docs/design.md §3).
const Skeleton& human_skeleton();

/// {"family", "joint_names", "joint_parents"}
nlohmann::json skeleton_to_json(const Skeleton& skeleton);
/// Throws InvalidInputError naming the missing or inconsistent field.
Skeleton skeleton_from_json(const nlohmann::json& json);

/// "human (24 joints)"
std::string skeleton_description(const Skeleton& skeleton);

}  // namespace skinpose
