#include "skinpose/body/makehuman_data.h"

#include <algorithm>
#include <cstdlib>

#include <fmt/format.h>

#include "skinpose/io/obj_io.h"
#include "skinpose/util/error.h"

namespace skinpose {

namespace {

constexpr std::string_view kTargetSuffix = ".target.gz";

void require_file(const std::filesystem::path& path) {
  if (!std::filesystem::is_regular_file(path)) {
    throw IoError(fmt::format("{}: no such file (MakeHuman data folder incomplete)", path.string()));
  }
}

}  // namespace

std::filesystem::path MakeHumanData::default_directory() {
  const char* from_environment = std::getenv("SKINPOSE_MAKEHUMAN");
  if (from_environment != nullptr && *from_environment != '\0') return from_environment;
  return std::filesystem::path("..") / "shared" / "data" / "makehuman";
}

MakeHumanData::MakeHumanData(const std::filesystem::path& directory) : directory_(directory) {
  if (!std::filesystem::is_directory(directory)) {
    throw IoError(fmt::format("{}: no such folder (MakeHuman data; set --body makehuman:DIR or SKINPOSE_MAKEHUMAN)", directory.string()));
  }
  const auto mesh_path = directory / "mesh" / "base.obj";
  const auto skeleton_path = directory / "rigs" / "default.mhskel";
  const auto weights_path = directory / "rigs" / "default_weights.mhw";
  const auto targets_path = directory / "targets";
  for (const auto& path : {mesh_path, skeleton_path, weights_path}) require_file(path);
  if (!std::filesystem::is_directory(targets_path)) {
    throw IoError(fmt::format("{}: no such folder (MakeHuman data folder incomplete)", targets_path.string()));
  }

  const Mesh base = read_obj(mesh_path);
  if (base.vertex_count() < kMakeHumanBodyVertexCount || base.triangle_count() < kMakeHumanBodyTriangleCount) {
    throw InvalidInputError(fmt::format("{}: {} vertices and {} triangles, expected the hm08 base mesh (19158 vertices)",
                                        mesh_path.string(), base.vertex_count(), base.triangle_count()));
  }
  base_vertices_ = base.vertices;
  body_triangles_ = base.triangles.topRows(kMakeHumanBodyTriangleCount);
  if (body_triangles_.maxCoeff() >= kMakeHumanBodyVertexCount) {
    throw InvalidInputError(fmt::format("{}: the first {} triangles are not the body (they use vertices past {})", mesh_path.string(),
                                        kMakeHumanBodyTriangleCount, kMakeHumanBodyVertexCount - 1));
  }

  skeleton_ = read_makehuman_skeleton(skeleton_path, base.vertex_count());
  bone_weights_ = read_makehuman_weights(weights_path, skeleton_, base.vertex_count());

  for (const auto& entry : std::filesystem::recursive_directory_iterator(targets_path)) {
    const std::string relative = std::filesystem::relative(entry.path(), targets_path).generic_string();
    if (entry.is_regular_file() && relative.ends_with(kTargetSuffix)) {
      target_names_.push_back(relative.substr(0, relative.size() - kTargetSuffix.size()));
    }
  }
  std::sort(target_names_.begin(), target_names_.end());
  if (std::filesystem::is_directory(directory / "poses")) {
    for (const auto& entry : std::filesystem::directory_iterator(directory / "poses")) {
      if (entry.is_regular_file() && entry.path().extension() == ".bvh") pose_files_.push_back(entry.path());
    }
    std::sort(pose_files_.begin(), pose_files_.end());
  }
  if (target_names_.empty()) throw IoError(fmt::format("{}: no .target.gz files (MakeHuman data folder incomplete)", targets_path.string()));
}

const MakeHumanBone& MakeHumanData::bone(const std::string& name) const {
  const auto found = skeleton_.bone_index.find(name);
  if (found == skeleton_.bone_index.end()) throw InvalidInputError(fmt::format("{}: the skeleton has no bone '{}'", directory_.string(), name));
  return skeleton_.bones[found->second];
}

const std::vector<std::int32_t>& MakeHumanData::joint_vertices(const std::string& joint) const {
  const auto found = skeleton_.joints.find(joint);
  if (found == skeleton_.joints.end()) throw InvalidInputError(fmt::format("{}: the skeleton has no joint '{}'", directory_.string(), joint));
  return found->second;
}

MorphTarget MakeHumanData::read_target(const std::string& name) const {
  return read_morph_target(directory_ / "targets" / (name + std::string(kTargetSuffix)), static_cast<int>(base_vertices_.rows()));
}

}  // namespace skinpose
