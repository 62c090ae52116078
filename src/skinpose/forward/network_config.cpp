#include "skinpose/forward/network_config.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "skinpose/util/error.h"
#include "skinpose/util/json_file.h"

namespace skinpose {

NetworkConfig NetworkConfig::standard(const Skeleton& skeleton) {
  NetworkConfig config;
  config.skeleton = skeleton;
  return config;
}

namespace {

/// The skeleton of a config; files from before skeletons were data carry only the human
/// skeleton's names and parents.
Skeleton config_skeleton(const nlohmann::json& json) {
  if (json.contains("skeleton")) return skeleton_from_json(json.at("skeleton"));
  const auto names = json.at("joint_names").get<std::vector<std::string>>();
  const auto parents = json_ints(json.at("joint_parents"));
  if (names != human_skeleton().joint_names() || parents != human_skeleton().joint_parents()) {
    throw InvalidInputError("network config: no skeleton, and its joints are not the human skeleton's");
  }
  return human_skeleton();
}

}  // namespace

nlohmann::json config_to_json(const NetworkConfig& c) {
  return {
      {"skeleton", skeleton_to_json(c.skeleton)},
      {"network_vertices", c.network_vertices},
      {"knn", c.knn},
      {"sparse_top_k", c.sparse_top_k},
      {"rig_widths", c.rig_widths},
      {"rig_global_width", c.rig_global_width},
      {"rig_head_width", c.rig_head_width},
      {"joint_skeleton_widths", c.joint_skeleton_widths},
      {"transfer_widths", c.transfer_widths},
      {"transfer_skeleton_widths", c.transfer_skeleton_widths},
      {"decoder_width", c.decoder_width},
      {"transfer_prior", c.transfer_prior},
      {"ablation",
       {{"plain_softmax", c.ablation.plain_softmax}, {"cross_entropy", c.ablation.cross_entropy}, {"all_ones_weights", c.ablation.all_ones_weights}}},
  };
}

NetworkConfig config_from_json(const nlohmann::json& json) {
  NetworkConfig c;
  try {
    c.skeleton = config_skeleton(json);
    c.network_vertices = json_int(json.at("network_vertices"));
    c.knn = json_int(json.at("knn"));
    c.sparse_top_k = json_int(json.at("sparse_top_k"));
    c.rig_widths = json_ints(json.at("rig_widths"));
    c.rig_global_width = json_int(json.at("rig_global_width"));
    c.rig_head_width = json_int(json.at("rig_head_width"));
    c.joint_skeleton_widths = json_ints(json.at("joint_skeleton_widths"));
    c.transfer_widths = json_ints(json.at("transfer_widths"));
    c.transfer_skeleton_widths = json_ints(json.at("transfer_skeleton_widths"));
    c.decoder_width = json_int(json.at("decoder_width"));
    c.transfer_prior = json.value("transfer_prior", std::string("source"));  // absent in files before it existed
    const auto& ablation = json.at("ablation");
    c.ablation.plain_softmax = ablation.at("plain_softmax").get<bool>();
    c.ablation.cross_entropy = ablation.at("cross_entropy").get<bool>();
    c.ablation.all_ones_weights = ablation.at("all_ones_weights").get<bool>();
  } catch (const nlohmann::json::exception& error) {
    throw InvalidInputError(fmt::format("network config: {}", error.what()));
  }
  if (c.knn < 1 || c.sparse_top_k < 1 || c.sparse_top_k > c.joint_count() || c.rig_widths.size() != 3 || c.transfer_widths.size() != 3 ||
      c.joint_skeleton_widths.empty() || c.transfer_skeleton_widths.empty()) {
    throw InvalidInputError("network config: k, top-k or layer counts out of range");
  }
  if (c.transfer_prior != "source" && c.transfer_prior != "skeleton_lbs") {
    throw InvalidInputError(fmt::format("network config: transfer_prior '{}' is not source or skeleton_lbs", c.transfer_prior));
  }
  return c;
}

}  // namespace skinpose
