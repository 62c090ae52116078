#pragma once
/// \file makehuman_data.h
/// MakeHuman's CC0 body assets as found in a data folder (see its README): the hm08 base
/// mesh, the morph targets, the default skeleton and its skin weights. Units are
/// decimetres here; MakeHumanBody converts to meters.

#include <array>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "skinpose/body/makehuman_rig_files.h"
#include "skinpose/body/makehuman_target.h"
#include "skinpose/mesh/mesh.h"

namespace skinpose {

/// Vertices 0..13379 and the first 13378 quads of base.obj are the body; the rest is
/// helper geometry (joint cubes, eyes, clothes helpers) that only the joints use.
inline constexpr int kMakeHumanBodyVertexCount = 13380;
inline constexpr int kMakeHumanBodyTriangleCount = 2 * 13378;

class MakeHumanData {
 public:
  /// `$SKINPOSE_MAKEHUMAN` when set, else `../shared/data/makehuman`.
  static std::filesystem::path default_directory();

  /// Reads mesh/base.obj, rigs/default.mhskel and rigs/default_weights.mhw, and lists
  /// targets/. Throws IoError naming the first missing file, ParseError for a corrupt one.
  explicit MakeHumanData(const std::filesystem::path& directory);

  const std::filesystem::path& directory() const { return directory_; }
  /// base_vertices  [19158,3] decimetres, the unmorphed base mesh including helpers
  const Vertices& base_vertices() const { return base_vertices_; }
  /// body_triangles  [26756,3] over vertices 0..13379
  const Triangles& body_triangles() const { return body_triangles_; }
  const std::vector<MakeHumanBone>& bones() const { return skeleton_.bones; }
  const MakeHumanBone& bone(const std::string& name) const;
  /// The vertices whose mean is the joint's position.
  const std::vector<std::int32_t>& joint_vertices(const std::string& joint) const;
  /// weights of each bone: (vertex, weight) pairs, not normalised per vertex
  const MakeHumanWeights& bone_weights() const { return bone_weights_; }
  /// Every target file under targets/, as relative names without ".target.gz"
  /// ("macrodetails/height/female-young-…-maxheight"), sorted.
  const std::vector<std::string>& target_names() const { return target_names_; }
  MorphTarget read_target(const std::string& name) const;
  /// The .bvh files under poses/, sorted; empty when the folder has none.
  const std::vector<std::filesystem::path>& pose_files() const { return pose_files_; }

 private:
  std::filesystem::path directory_;
  Vertices base_vertices_;
  Triangles body_triangles_;
  MakeHumanSkeleton skeleton_;
  MakeHumanWeights bone_weights_;
  std::vector<std::string> target_names_;
  std::vector<std::filesystem::path> pose_files_;
};

}  // namespace skinpose
