#include "skinpose/forward/network_config.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "skinpose/util/error.h"

namespace skinpose {

namespace {
// The 24 SMPL joints (DESIGN §3). nn/ does not depend on body/, so the table is restated;
// tests check it equals body/skeleton's.
const std::vector<std::string> kSmplNames = {
    "pelvis", "left_hip", "right_hip", "spine1", "left_knee", "right_knee", "spine2", "left_ankle",
    "right_ankle", "spine3", "left_foot", "right_foot", "neck", "left_collar", "right_collar", "head",
    "left_shoulder", "right_shoulder", "left_elbow", "right_elbow", "left_wrist", "right_wrist", "left_hand", "right_hand"};
const std::vector<int> kSmplParents = {-1, 0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 9, 9, 12, 13, 14, 16, 17, 18, 19, 20, 21};
}  // namespace

NetworkConfig NetworkConfig::standard() {
  NetworkConfig config;
  config.joint_names = kSmplNames;
  config.joint_parents = kSmplParents;
  return config;
}

nlohmann::json config_to_json(const NetworkConfig& c) {
  return {
      {"joint_names", c.joint_names},
      {"joint_parents", c.joint_parents},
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
    c.joint_names = json.at("joint_names").get<std::vector<std::string>>();
    c.joint_parents = json.at("joint_parents").get<std::vector<int>>();
    c.network_vertices = json.at("network_vertices").get<int>();
    c.knn = json.at("knn").get<int>();
    c.sparse_top_k = json.at("sparse_top_k").get<int>();
    c.rig_widths = json.at("rig_widths").get<std::vector<int>>();
    c.rig_global_width = json.at("rig_global_width").get<int>();
    c.rig_head_width = json.at("rig_head_width").get<int>();
    c.joint_skeleton_widths = json.at("joint_skeleton_widths").get<std::vector<int>>();
    c.transfer_widths = json.at("transfer_widths").get<std::vector<int>>();
    c.transfer_skeleton_widths = json.at("transfer_skeleton_widths").get<std::vector<int>>();
    c.decoder_width = json.at("decoder_width").get<int>();
    c.transfer_prior = json.value("transfer_prior", std::string("source"));  // absent in files before it existed
    const auto& ablation = json.at("ablation");
    c.ablation.plain_softmax = ablation.at("plain_softmax").get<bool>();
    c.ablation.cross_entropy = ablation.at("cross_entropy").get<bool>();
    c.ablation.all_ones_weights = ablation.at("all_ones_weights").get<bool>();
  } catch (const nlohmann::json::exception& error) {
    throw InvalidInputError(fmt::format("network config: {}", error.what()));
  }
  if (c.joint_names.size() != c.joint_parents.size() || c.joint_names.empty()) {
    throw InvalidInputError("network config: joint_names and joint_parents differ in length");
  }
  for (std::size_t j = 0; j < c.joint_parents.size(); ++j) {
    if (c.joint_parents[j] >= static_cast<int>(j) || c.joint_parents[j] < -1) throw InvalidInputError("network config: parents must precede children");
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
