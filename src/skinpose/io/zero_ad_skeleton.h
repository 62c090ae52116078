#pragma once
/// \file zero_ad_skeleton.h
/// 0 A.D.'s skeleton XML (the game's art/skeletons/*.xml): the names and tree of the bones a
/// PMD mesh only numbers. A `<standard_skeleton>` lists its bones as nested `<bone name="…">`
/// elements; a PMD's bones are that list in document order (the biped's 46, its hip first).

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace skinpose {

struct BoneTree {
  std::vector<std::string> names;
  std::vector<int> parents;  ///< −1 for a root; a parent comes before its children
};

/// The first standard skeleton in `xml` with exactly `bone_count` bones, or nullopt when
/// none has. Throws ParseError naming `source` where a `<bone>` element is not closed or has
/// no name.
std::optional<BoneTree> standard_skeleton(const std::string& xml, int bone_count, const std::string& source);

/// The skeleton file a PMD's bones are named by: NAME.skeleton.xml beside NAME.pmd.
std::filesystem::path pmd_skeleton_path(const std::filesystem::path& pmd);

}  // namespace skinpose
