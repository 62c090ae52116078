#include "skinpose/eval/limb_directions.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <fmt/format.h>

#include "skinpose/mesh/joint_names.h"
#include "skinpose/mesh/nearest_rotation.h"
#include "skinpose/util/error.h"

namespace skinpose {

namespace {

/// A limb's first joint must lie this share of the limb's size off its vertices' centre for
/// the direction between them to mean something.
constexpr double kMinimumArm = 0.1;

bool holds(const std::string& squashed, std::initializer_list<std::string_view> words) {
  return std::any_of(words.begin(), words.end(), [&](std::string_view word) { return squashed.find(word) != std::string::npos; });
}

bool has_token(const std::vector<std::string>& tokens, std::string_view word) {
  return std::find(tokens.begin(), tokens.end(), word) != tokens.end();
}

Limb sided(JointSide side, Limb left, Limb right) { return side == JointSide::left ? left : right; }

/// The limb a joint named `name` moves, given its parent's (parents named first).
std::optional<Limb> limb_of(const std::string& name, std::optional<Limb> parent) {
  const std::vector<std::string> tokens = name_tokens(name);
  std::string squashed;
  for (const std::string& token : tokens) squashed += token;
  const JointSide side = side_of(tokens);
  const auto is = [&](Limb limb) { return parent == limb; };
  const bool below_upper_arm = is(Limb::left_upper_arm) || is(Limb::right_upper_arm);
  const bool below_thigh = is(Limb::left_thigh) || is(Limb::right_thigh);
  if (holds(squashed, {"finger", "thumb", "hand", "wrist", "foot", "toe", "ankle", "clavicle", "shoulder", "collar"})) return std::nullopt;
  if (is(Limb::head)) return Limb::head;  // the face and what the head wears
  if (side != JointSide::none) {
    if (holds(squashed, {"forearm", "lowerarm"}) || (below_upper_arm && (has_token(tokens, "elbow") || has_token(tokens, "arm")))) {
      return sided(side, Limb::left_forearm, Limb::right_forearm);
    }
    if (holds(squashed, {"upperarm", "humerus"}) || has_token(tokens, "arm")) return sided(side, Limb::left_upper_arm, Limb::right_upper_arm);
    if (holds(squashed, {"calf", "shin", "lowerleg", "tibia"}) || (below_thigh && (has_token(tokens, "knee") || has_token(tokens, "leg")))) {
      return sided(side, Limb::left_shin, Limb::right_shin);
    }
    if (holds(squashed, {"thigh", "upleg", "upperleg", "femur"}) || has_token(tokens, "hip") || has_token(tokens, "leg")) {
      return sided(side, Limb::left_thigh, Limb::right_thigh);
    }
    return std::nullopt;
  }
  if (holds(squashed, {"head", "neck", "skull"})) return Limb::head;
  if (holds(squashed, {"spine", "chest", "torso", "abdomen", "trunk", "body"})) return Limb::spine;
  return std::nullopt;
}

}  // namespace

std::string_view limb_name(Limb limb) {
  static constexpr std::array<std::string_view, kLimbCount> names = {"left upper arm", "left forearm", "right upper arm", "right forearm",
                                                                      "left thigh",     "left shin",    "right thigh",     "right shin",
                                                                      "spine",          "head"};
  return names[static_cast<std::size_t>(limb)];
}

std::vector<std::optional<Limb>> joint_limbs(const Skin& skin) {
  const auto joints = static_cast<std::size_t>(skin.joint_count());
  std::vector<std::optional<Limb>> limbs(joints);
  std::vector<int> state(joints, 0);  // 0: not yet, 1: on the way (a cycle), 2: done
  const std::function<void(std::size_t)> classify = [&](std::size_t j) {
    if (state[j] != 0) return;
    state[j] = 1;
    const int parent = skin.joint_parents[j];
    std::optional<Limb> parent_limb;
    if (parent >= 0 && static_cast<std::size_t>(parent) < joints) {
      classify(static_cast<std::size_t>(parent));
      if (state[static_cast<std::size_t>(parent)] == 2) parent_limb = limbs[static_cast<std::size_t>(parent)];
    }
    limbs[j] = limb_of(skin.joint_names[j], parent_limb);
    state[j] = 2;
  };
  for (std::size_t j = 0; j < joints; ++j) classify(j);
  return limbs;
}

LimbBindings bind_limbs(const Mesh& rest, std::string_view name) {
  if (!rest.skin) throw InvalidInputError(fmt::format("{}: has no skin to find its limbs by", name));
  const Skin& skin = *rest.skin;
  const std::vector<std::optional<Limb>> limbs = joint_limbs(skin);
  LimbBindings bindings;
  for (Eigen::Index v = 0; v < rest.vertices.rows(); ++v) {
    Eigen::Index slot = 0;
    const float weight = skin.vertex_weights.row(v).maxCoeff(&slot);
    const int joint = skin.vertex_joints(v, slot);
    if (weight < 0.5f || joint < 0 || joint >= skin.joint_count()) continue;
    if (const auto limb = limbs[static_cast<std::size_t>(joint)]) bindings[static_cast<std::size_t>(*limb)].vertices.push_back(static_cast<int>(v));
  }
  for (int l = 0; l < kLimbCount; ++l) {
    LimbBinding& binding = bindings[static_cast<std::size_t>(l)];
    if (binding.vertices.size() < 3) {
      binding.vertices.clear();
      continue;
    }
    // The limb's first joint: the highest of its joints in the tree (the fewest ancestors).
    int first = -1, first_depth = 0;
    for (int j = 0; j < skin.joint_count(); ++j) {
      if (limbs[static_cast<std::size_t>(j)] != static_cast<Limb>(l)) continue;
      int depth = 0;
      for (int a = skin.joint_parents[static_cast<std::size_t>(j)]; a >= 0 && depth <= skin.joint_count(); a = skin.joint_parents[static_cast<std::size_t>(a)]) ++depth;
      if (first < 0 || depth < first_depth) first = j, first_depth = depth;
    }
    const Eigen::Vector3d joint = skin.inverse_bind_matrices[static_cast<std::size_t>(first)].cast<double>().inverse().block<3, 1>(0, 3);
    Eigen::Vector3d centre = Eigen::Vector3d::Zero(), low = Eigen::Vector3d::Constant(1e300), high = -low;
    for (const int v : binding.vertices) {
      const Eigen::Vector3d p = rest.vertices.row(v).transpose().cast<double>();
      centre += p, low = low.cwiseMin(p), high = high.cwiseMax(p);
    }
    centre /= static_cast<double>(binding.vertices.size());
    const Eigen::Vector3d arm = centre - joint;
    if (arm.norm() < kMinimumArm * (high - low).norm()) {
      binding.vertices.clear();
      continue;
    }
    binding.rest_direction = arm.normalized();
  }
  return bindings;
}

LimbDirections limb_directions(const LimbBindings& limbs, const Vertices& rest, const Vertices& posed) {
  LimbDirections directions;
  for (int l = 0; l < kLimbCount; ++l) {
    const LimbBinding& limb = limbs[static_cast<std::size_t>(l)];
    if (limb.vertices.empty()) continue;
    Eigen::Vector3d rest_centre = Eigen::Vector3d::Zero(), posed_centre = Eigen::Vector3d::Zero();
    for (const int v : limb.vertices) rest_centre += rest.row(v).transpose().cast<double>(), posed_centre += posed.row(v).transpose().cast<double>();
    rest_centre /= static_cast<double>(limb.vertices.size());
    posed_centre /= static_cast<double>(limb.vertices.size());
    Eigen::Matrix3d cross = Eigen::Matrix3d::Zero();
    for (const int v : limb.vertices) {
      cross += (posed.row(v).transpose().cast<double>() - posed_centre) * (rest.row(v).cast<double>() - rest_centre.transpose());
    }
    directions[static_cast<std::size_t>(l)] = nearest_rotation(cross) * limb.rest_direction;
  }
  return directions;
}

LimbDirections rotated(const LimbDirections& directions, const Eigen::Matrix3d& rotation) {
  LimbDirections out;
  for (int l = 0; l < kLimbCount; ++l) {
    if (const auto& d = directions[static_cast<std::size_t>(l)]) out[static_cast<std::size_t>(l)] = rotation * *d;
  }
  return out;
}

LimbAgreement limb_agreement(const LimbDirections& a, const LimbDirections& b) {
  LimbAgreement agreement;
  double sum = 0;
  for (int l = 0; l < kLimbCount; ++l) {
    const auto& x = a[static_cast<std::size_t>(l)];
    const auto& y = b[static_cast<std::size_t>(l)];
    if (!x || !y) continue;
    sum += std::atan2(x->cross(*y).norm(), x->dot(*y)) * 180.0 / M_PI;
    ++agreement.limbs;
  }
  agreement.degrees = agreement.limbs > 0 ? sum / agreement.limbs : 0.0;
  return agreement;
}

}  // namespace skinpose
