#include "skinpose/body/makehuman_data.h"

#include <algorithm>
#include <cstdlib>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "skinpose/io/obj_io.h"
#include "skinpose/util/error.h"
#include "skinpose/util/read_file.h"

namespace skinpose {

namespace {

constexpr std::string_view kTargetSuffix = ".target.gz";

nlohmann::json read_json(const std::filesystem::path& path) {
  try {
    return nlohmann::json::parse(read_file_bytes(path));
  } catch (const nlohmann::json::parse_error& error) {
    throw ParseError(fmt::format("{}: not valid JSON (byte {})", path.string(), error.byte));
  }
}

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

  const nlohmann::json skeleton = read_json(skeleton_path);
  try {
    for (const auto& [name, bone] : skeleton.at("bones").items()) {
      MakeHumanBone entry;
      entry.name = name;
      entry.parent = bone.at("parent").is_null() ? "" : bone.at("parent").get<std::string>();
      entry.head = bone.at("head").get<std::string>();
      entry.tail = bone.at("tail").get<std::string>();
      const auto plane = skeleton.at("planes").at(bone.at("rotation_plane").get<std::string>()).get<std::vector<std::string>>();
      if (plane.size() != 3) throw ParseError(fmt::format("{}: plane of bone '{}' does not have 3 joints", skeleton_path.string(), name));
      entry.plane = {plane[0], plane[1], plane[2]};
      bone_index_[name] = bones_.size();
      bones_.push_back(std::move(entry));
    }
    for (const auto& [name, vertices] : skeleton.at("joints").items()) {
      auto list = vertices.get<std::vector<std::int32_t>>();
      for (const std::int32_t v : list) {
        if (v < 0 || v >= base.vertex_count()) throw InvalidInputError(fmt::format("{}: joint '{}' uses vertex {}", skeleton_path.string(), name, v));
      }
      joints_[name] = std::move(list);
    }
  } catch (const nlohmann::json::exception& error) {
    throw ParseError(fmt::format("{}: malformed skeleton ({})", skeleton_path.string(), error.what()));
  }
  for (const MakeHumanBone& bone : bones_) {
    for (const std::string& joint : {bone.head, bone.tail, bone.plane[0], bone.plane[1], bone.plane[2]}) {
      if (!joints_.contains(joint)) throw ParseError(fmt::format("{}: bone '{}' uses undefined joint '{}'", skeleton_path.string(), bone.name, joint));
    }
    if (!bone.parent.empty() && !bone_index_.contains(bone.parent)) {
      throw ParseError(fmt::format("{}: bone '{}' has undefined parent '{}'", skeleton_path.string(), bone.name, bone.parent));
    }
  }

  const nlohmann::json weights = read_json(weights_path);
  try {
    for (const auto& [bone, pairs] : weights.at("weights").items()) {
      if (!bone_index_.contains(bone)) throw ParseError(fmt::format("{}: weights for unknown bone '{}'", weights_path.string(), bone));
      auto& list = bone_weights_[bone];
      for (const auto& pair : pairs) {
        const auto vertex = pair.at(0).get<std::int32_t>();
        const auto weight = pair.at(1).get<float>();
        if (vertex < 0 || vertex >= base.vertex_count() || !(weight >= 0.0f)) {
          throw InvalidInputError(fmt::format("{}: bone '{}' has entry ({}, {})", weights_path.string(), bone, vertex, weight));
        }
        list.emplace_back(vertex, weight);
      }
    }
  } catch (const nlohmann::json::exception& error) {
    throw ParseError(fmt::format("{}: malformed weights ({})", weights_path.string(), error.what()));
  }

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
  const auto found = bone_index_.find(name);
  if (found == bone_index_.end()) throw InvalidInputError(fmt::format("{}: the skeleton has no bone '{}'", directory_.string(), name));
  return bones_[found->second];
}

const std::vector<std::int32_t>& MakeHumanData::joint_vertices(const std::string& joint) const {
  const auto found = joints_.find(joint);
  if (found == joints_.end()) throw InvalidInputError(fmt::format("{}: the skeleton has no joint '{}'", directory_.string(), joint));
  return found->second;
}

MorphTarget MakeHumanData::read_target(const std::string& name) const {
  return read_morph_target(directory_ / "targets" / (name + std::string(kTargetSuffix)), static_cast<int>(base_vertices_.rows()));
}

}  // namespace skinpose
