#pragma once
/// \file makehuman_rig_files.h
/// MakeHuman's rig files: the skeleton (`.mhskel`: bones with parents, head and tail joints
/// and rotation planes; joints as lists of base-mesh vertices) and its skin weights (`.mhw`:
/// per bone, (vertex, weight) pairs). Both are JSON; every index is checked against the base
/// mesh, every name against the skeleton, and a malformed file is a ParseError naming it.

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace skinpose {

struct MakeHumanBone {
  std::string name;
  std::string parent;  ///< "" for the root
  std::string head;    ///< joint names; a joint's position is the mean of its vertices
  std::string tail;
  /// the rotation plane's three joints (p1, p2, p3): they orient the bone's rest frame
  std::array<std::string, 3> plane;
};

struct MakeHumanSkeleton {
  std::vector<MakeHumanBone> bones;  ///< in the file's order
  std::map<std::string, std::size_t> bone_index;
  /// joint name → the vertices whose mean is its position
  std::map<std::string, std::vector<std::int32_t>> joints;
};

/// Bone name → (vertex, weight) pairs, not normalised per vertex.
using MakeHumanWeights = std::map<std::string, std::vector<std::pair<std::int32_t, float>>>;

/// The `.mhskel` file, its joints' vertices below `vertex_count`.
MakeHumanSkeleton read_makehuman_skeleton(const std::filesystem::path& path, int vertex_count);

/// The `.mhw` file, for the bones of `skeleton`, vertices below `vertex_count`.
MakeHumanWeights read_makehuman_weights(const std::filesystem::path& path, const MakeHumanSkeleton& skeleton, int vertex_count);

}  // namespace skinpose
