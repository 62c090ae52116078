#include "skinpose/mesh/rig.h"

#include <cmath>

#include <Eigen/LU>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "skinpose/util/atomic_file.h"
#include "skinpose/util/error.h"
#include "skinpose/util/json_file.h"
#include "skinpose/util/read_file.h"

namespace skinpose {

namespace {
constexpr const char* kRigFormat = "skinpose-rig";
constexpr int kRigVersion = 1;
}  // namespace

void validate_rig(const Rig& rig, const std::string& source) {
  const int joints = rig.joint_count();
  if (static_cast<int>(rig.joint_parents.size()) != joints || rig.joints.rows() != joints) {
    throw InvalidInputError(fmt::format("{}: rig has {} joint names, {} parents and {} joint positions", source, joints,
                                        rig.joint_parents.size(), rig.joints.rows()));
  }
  for (int j = 0; j < joints; ++j) {
    if (rig.joint_parents[j] < -1 || rig.joint_parents[j] >= j) {
      throw InvalidInputError(fmt::format("{}: joint '{}' has parent {}; parents must precede their children", source,
                                          rig.joint_names[j], rig.joint_parents[j]));
    }
  }
  if (!rig.joints.allFinite()) throw InvalidInputError(fmt::format("{}: rig has a non-finite joint position", source));
  if (rig.vertex_joints.rows() != rig.vertex_weights.rows() || rig.vertex_joints.cols() != rig.vertex_weights.cols()) {
    throw InvalidInputError(fmt::format("{}: rig influence joints and weights differ in shape", source));
  }
  for (Eigen::Index v = 0; v < rig.vertex_weights.rows(); ++v) {
    double sum = 0.0;
    for (Eigen::Index k = 0; k < rig.vertex_weights.cols(); ++k) {
      const float weight = rig.vertex_weights(v, k);
      const int joint = rig.vertex_joints(v, k);
      if (!std::isfinite(weight) || weight < 0.0f || joint < 0 || joint >= joints) {
        throw InvalidInputError(fmt::format("{}: vertex {} has influence (joint {}, weight {})", source, v, joint, weight));
      }
      sum += weight;
    }
    if (std::abs(sum - 1.0) > 1e-4) {
      throw InvalidInputError(fmt::format("{}: weights of vertex {} sum to {:.6g}, expected 1", source, v, sum));
    }
  }
}

std::vector<int> dominant_joints(const Rig& rig) {
  std::vector<int> dominant(static_cast<std::size_t>(rig.vertex_count()), 0);
  for (Eigen::Index v = 0; v < rig.vertex_weights.rows(); ++v) {
    Eigen::Index best = 0;
    rig.vertex_weights.row(v).maxCoeff(&best);
    dominant[v] = rig.vertex_joints(v, best);
  }
  return dominant;
}

Skin rig_skin(const Rig& rig, const std::vector<Eigen::Matrix4f>& joint_frames) {
  if (!joint_frames.empty() && static_cast<int>(joint_frames.size()) != rig.joint_count()) {
    throw InvalidInputError(fmt::format("rig skin: {} joint frames for {} joints", joint_frames.size(), rig.joint_count()));
  }
  Skin skin;
  skin.joint_names = rig.joint_names;
  skin.joint_parents = rig.joint_parents;
  skin.vertex_joints = rig.vertex_joints;
  skin.vertex_weights = rig.vertex_weights;
  for (int j = 0; j < rig.joint_count(); ++j) {
    Eigen::Matrix4f frame = Eigen::Matrix4f::Identity();
    if (joint_frames.empty()) {
      frame.topRightCorner<3, 1>() = rig.joints.row(j).transpose();
    } else {
      frame = joint_frames[static_cast<std::size_t>(j)];
    }
    skin.inverse_bind_matrices.push_back(frame.inverse());
  }
  return skin;
}

void write_rig(const std::filesystem::path& path, const Rig& rig) {
  validate_rig(rig, path.string());
  nlohmann::json json;
  json["format"] = kRigFormat;
  json["version"] = kRigVersion;
  json["joint_names"] = rig.joint_names;
  json["joint_parents"] = rig.joint_parents;
  json["joints"] = nlohmann::json::array();
  for (int j = 0; j < rig.joint_count(); ++j) json["joints"].push_back({rig.joints(j, 0), rig.joints(j, 1), rig.joints(j, 2)});
  json["vertex_joints"] = nlohmann::json::array();
  json["vertex_weights"] = nlohmann::json::array();
  for (Eigen::Index v = 0; v < rig.vertex_weights.rows(); ++v) {
    nlohmann::json joints = nlohmann::json::array();
    nlohmann::json weights = nlohmann::json::array();
    for (Eigen::Index k = 0; k < rig.vertex_weights.cols(); ++k) {
      joints.push_back(rig.vertex_joints(v, k));
      weights.push_back(rig.vertex_weights(v, k));
    }
    json["vertex_joints"].push_back(std::move(joints));
    json["vertex_weights"].push_back(std::move(weights));
  }
  const std::string text = json.dump();
  write_file_atomically(path, [&](std::ostream& stream) { stream << text << '\n'; });
}

Rig read_rig(const std::filesystem::path& path) {
  const std::string source = path.string();
  const nlohmann::json json = read_json_file(path);
  if (string_field(json, "format") != kRigFormat) {
    throw ParseError(fmt::format("{}: not a skinpose rig file (expected \"format\": \"{}\")", source, kRigFormat));
  }
  if (integer_field(json, "version") != kRigVersion) {
    throw InvalidInputError(fmt::format("{}: rig format version {} is not supported (expected {})", source, integer_field(json, "version"), kRigVersion));
  }
  Rig rig;
  try {
    rig.joint_names = json.at("joint_names").get<std::vector<std::string>>();
    rig.joint_parents = json_ints(json.at("joint_parents"));
    const auto& joints = json.at("joints");
    rig.joints.resize(static_cast<Eigen::Index>(joints.size()), 3);
    for (std::size_t j = 0; j < joints.size(); ++j) {
      for (int c = 0; c < 3; ++c) rig.joints(static_cast<Eigen::Index>(j), c) = joints.at(j).at(c).get<float>();
    }
    const auto& vertex_joints = json.at("vertex_joints");
    const auto& vertex_weights = json.at("vertex_weights");
    if (vertex_joints.size() != vertex_weights.size()) throw InvalidInputError(fmt::format("{}: vertex_joints and vertex_weights differ in length", source));
    const std::size_t slots = vertex_weights.empty() ? 0 : vertex_weights.at(0).size();
    rig.vertex_joints.resize(static_cast<Eigen::Index>(vertex_joints.size()), static_cast<Eigen::Index>(slots));
    rig.vertex_weights.resize(static_cast<Eigen::Index>(vertex_weights.size()), static_cast<Eigen::Index>(slots));
    for (std::size_t v = 0; v < vertex_weights.size(); ++v) {
      if (vertex_joints.at(v).size() != slots || vertex_weights.at(v).size() != slots) {
        throw InvalidInputError(fmt::format("{}: vertex {} has a different number of influences", source, v));
      }
      for (std::size_t k = 0; k < slots; ++k) {
        rig.vertex_joints(static_cast<Eigen::Index>(v), static_cast<Eigen::Index>(k)) = json_int(vertex_joints.at(v).at(k));
        rig.vertex_weights(static_cast<Eigen::Index>(v), static_cast<Eigen::Index>(k)) = vertex_weights.at(v).at(k).get<float>();
      }
    }
  } catch (const nlohmann::json::exception& error) {
    throw ParseError(fmt::format("{}: malformed rig ({})", source, error.what()));
  }
  validate_rig(rig, source);
  return rig;
}

}  // namespace skinpose
