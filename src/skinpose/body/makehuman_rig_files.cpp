#include "skinpose/body/makehuman_rig_files.h"

#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "skinpose/util/error.h"
#include "skinpose/util/json_file.h"

namespace skinpose {
namespace {

/// An integer in [0, count): a float or an out-of-range number is refused before any cast.
std::int32_t vertex_index(const nlohmann::json& value, int count, const std::string& what) {
  if (!value.is_number_integer() || value.get<long long>() < 0 || value.get<long long>() >= count) {
    throw InvalidInputError(fmt::format("{} uses vertex {} of a mesh of {}", what, value.dump(), count));
  }
  return static_cast<std::int32_t>(value.get<long long>());
}

}  // namespace

MakeHumanSkeleton read_makehuman_skeleton(const std::filesystem::path& path, int vertex_count) {
  const nlohmann::json skeleton = read_json_file(path);
  const std::string source = path.string();
  MakeHumanSkeleton out;
  try {
    for (const auto& [name, bone] : skeleton.at("bones").items()) {
      MakeHumanBone entry;
      entry.name = name;
      entry.parent = bone.at("parent").is_null() ? "" : bone.at("parent").get<std::string>();
      entry.head = bone.at("head").get<std::string>();
      entry.tail = bone.at("tail").get<std::string>();
      const auto plane = skeleton.at("planes").at(bone.at("rotation_plane").get<std::string>()).get<std::vector<std::string>>();
      if (plane.size() != 3) throw ParseError(fmt::format("{}: plane of bone '{}' does not have 3 joints", source, name));
      entry.plane = {plane[0], plane[1], plane[2]};
      out.bone_index[name] = out.bones.size();
      out.bones.push_back(std::move(entry));
    }
    for (const auto& [name, vertices] : skeleton.at("joints").items()) {
      if (!vertices.is_array()) throw ParseError(fmt::format("{}: joint '{}' is not a list of vertices", source, name));
      auto& list = out.joints[name];
      for (const auto& v : vertices) list.push_back(vertex_index(v, vertex_count, fmt::format("{}: joint '{}'", source, name)));
    }
  } catch (const nlohmann::json::exception& error) {
    throw ParseError(fmt::format("{}: malformed skeleton ({})", source, error.what()));
  }
  for (const MakeHumanBone& bone : out.bones) {
    for (const std::string& joint : {bone.head, bone.tail, bone.plane[0], bone.plane[1], bone.plane[2]}) {
      if (!out.joints.contains(joint)) throw ParseError(fmt::format("{}: bone '{}' uses undefined joint '{}'", source, bone.name, joint));
    }
    if (!bone.parent.empty() && !out.bone_index.contains(bone.parent)) {
      throw ParseError(fmt::format("{}: bone '{}' has undefined parent '{}'", source, bone.name, bone.parent));
    }
  }
  return out;
}

MakeHumanWeights read_makehuman_weights(const std::filesystem::path& path, const MakeHumanSkeleton& skeleton, int vertex_count) {
  const nlohmann::json weights = read_json_file(path);
  const std::string source = path.string();
  MakeHumanWeights out;
  try {
    for (const auto& [bone, pairs] : weights.at("weights").items()) {
      if (!skeleton.bone_index.contains(bone)) throw ParseError(fmt::format("{}: weights for unknown bone '{}'", source, bone));
      if (!pairs.is_array()) throw ParseError(fmt::format("{}: weights of bone '{}' are not a list", source, bone));
      auto& list = out[bone];
      for (const auto& pair : pairs) {
        const std::string what = fmt::format("{}: bone '{}'", source, bone);
        const std::int32_t vertex = vertex_index(pair.at(0), vertex_count, what);
        const nlohmann::json& weight = pair.at(1);
        // Checked as a double: casting one past float's range to float is undefined.
        const double value = weight.is_number() ? weight.get<double>() : -1.0;
        if (!(value >= 0.0) || value > std::numeric_limits<float>::max()) {
          throw InvalidInputError(fmt::format("{} has weight {} for vertex {}", what, weight.dump(), vertex));
        }
        list.emplace_back(vertex, static_cast<float>(value));
      }
    }
  } catch (const nlohmann::json::exception& error) {
    throw ParseError(fmt::format("{}: malformed weights ({})", source, error.what()));
  }
  return out;
}

}  // namespace skinpose
