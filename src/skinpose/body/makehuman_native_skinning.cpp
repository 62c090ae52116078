#include "skinpose/body/makehuman_native_skinning.h"

#include <cmath>
#include <functional>
#include <map>
#include <numbers>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "skinpose/body/makehuman_body.h"
#include "skinpose/rig/skeleton.h"
#include "skinpose/util/error.h"

namespace skinpose {

namespace {

constexpr float kMinimumWeight = 1e-4f;  // MakeHuman drops smaller weights too

/// The part of `rotation` about `axis` (unit), by swing-twist decomposition.
Eigen::Quaterniond twist_about(const Eigen::Quaterniond& rotation, const Eigen::Vector3d& axis) {
  const Eigen::Vector3d along = rotation.vec().dot(axis) * axis;
  Eigen::Quaterniond twist(rotation.w(), along.x(), along.y(), along.z());
  if (twist.norm() < 1e-12) return Eigen::Quaterniond::Identity();  // a half-turn swing: no defined twist
  return twist.normalized();
}

Eigen::Quaterniond fraction_of(const Eigen::Quaterniond& rotation, double fraction) {
  return Eigen::Quaterniond::Identity().slerp(fraction, rotation);
}

/// A rotation about a uniformly random axis by an angle uniform in [0, max_degrees].
Eigen::Matrix3d random_turn(float max_degrees, Random& random) {
  Eigen::Vector3d axis(random.normal(), random.normal(), random.normal());
  if (axis.norm() < 1e-9) axis = Eigen::Vector3d::UnitY();
  const double angle = random.uniform() * max_degrees * std::numbers::pi / 180.0;
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

}  // namespace

MakeHumanNativeSkinning::MakeHumanNativeSkinning(const MakeHumanData& data, const std::vector<std::int32_t>& body_vertices) {
  // Bones in an order where parents come first.
  std::map<std::string, int> index;
  std::vector<const MakeHumanBone*> ordered;
  std::function<void(const MakeHumanBone&)> add = [&](const MakeHumanBone& bone) {
    if (index.contains(bone.name)) return;
    if (!bone.parent.empty()) add(data.bone(bone.parent));
    index[bone.name] = static_cast<int>(ordered.size());
    ordered.push_back(&bone);
  };
  for (const MakeHumanBone& bone : data.bones()) add(bone);

  const MakeHumanJointMapping& mapping = makehuman_joint_mapping();
  std::map<std::string, int> kept_joint;
  for (int j = 0; j < human_skeleton().joint_count(); ++j) {
    for (const std::string& bone : mapping.kept_bones[j]) kept_joint[bone] = j;
  }
  auto joint_position = [&](const std::string& joint) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const std::int32_t v : data.joint_vertices(joint)) sum += data.base_vertices().row(v).transpose().cast<double>();
    return Eigen::Vector3d(sum / static_cast<double>(data.joint_vertices(joint).size()));
  };
  for (const MakeHumanBone* bone : ordered) {
    parents_.push_back(bone->parent.empty() ? -1 : index.at(bone->parent));
    head_joints_.push_back(bone->head);
    const auto kept = kept_joint.find(bone->name);
    const int parent = parents_.back();
    if (kept != kept_joint.end()) region_.push_back(kept->second);
    else if (parent >= 0) region_.push_back(region_[static_cast<std::size_t>(parent)]);
    else throw InvalidInputError(fmt::format("{}: root bone '{}' maps to no joint", data.directory().string(), bone->name));
    const Eigen::Vector3d direction = joint_position(bone->tail) - joint_position(bone->head);
    twist_axes_.push_back(direction.norm() > 1e-9 ? Eigen::Vector3d(direction.normalized()) : Eigen::Vector3d::UnitY());
  }

  for (const std::vector<std::string>& chain : {std::vector<std::string>{"spine04", "spine03"}, {"neck01", "neck02", "neck03"}}) {
    bend_chains_.emplace_back();
    for (const std::string& bone : chain) bend_chains_.back().push_back(index.at(bone));
  }
  for (const char* side : {".L", ".R"}) {
    const auto at = [&](const char* bone) { return index.at(std::string(bone) + side); };
    // The upper limbs' own twist is shared with their second segment; the hand's and the
    // foot's twist is shared with the forearm's and the shin's twist bone.
    twists_.push_back({at("upperarm01"), at("upperarm02"), at("upperarm01")});
    twists_.push_back({at("upperleg01"), at("upperleg02"), at("upperleg01")});
    twists_.push_back({at("wrist"), at("lowerarm02"), at("lowerarm02")});
    twists_.push_back({at("foot"), at("lowerleg02"), at("lowerleg02")});
  }
  position_bones_.resize(human_skeleton().joint_count());
  for (int j = 0; j < human_skeleton().joint_count(); ++j) {
    for (const std::string& bone : mapping.position_bones[j]) position_bones_[j].push_back(index.at(data.bone(bone).name));
  }

  // Weights per model vertex, normalised.
  std::vector<std::vector<std::pair<std::int32_t, float>>> per_vertex(kMakeHumanBodyVertexCount);
  for (const auto& [bone, pairs] : data.bone_weights()) {
    const auto found = index.find(bone);
    if (found == index.end()) throw InvalidInputError(fmt::format("{}: weights name an unknown bone '{}'", data.directory().string(), bone));
    for (const auto& [vertex, weight] : pairs) {
      if (vertex < kMakeHumanBodyVertexCount && weight >= kMinimumWeight) per_vertex[vertex].emplace_back(found->second, weight);
    }
  }
  weight_offsets_.push_back(0);
  for (const std::int32_t v : body_vertices) {
    if (v < 0 || v >= kMakeHumanBodyVertexCount) throw InvalidInputError(fmt::format("native skinning: body vertex {} outside [0, {})", v, kMakeHumanBodyVertexCount));
    double total = 0.0;
    for (const auto& [bone, weight] : per_vertex[v]) total += weight;
    if (total <= 0.0) throw InvalidInputError(fmt::format("{}: body vertex {} has no skin weight", data.directory().string(), v));
    for (const auto& [bone, weight] : per_vertex[v]) {
      weight_bones_.push_back(bone);
      weight_values_.push_back(static_cast<float>(weight / total));
    }
    weight_offsets_.push_back(static_cast<std::int32_t>(weight_bones_.size()));
  }
}

std::vector<Eigen::Matrix3d> MakeHumanNativeSkinning::bone_rotations(const Pose& pose, float perturbation_degrees, Random& random) const {
  std::vector<Eigen::Matrix3d> world(static_cast<std::size_t>(human_skeleton().joint_count()));  // each region's intended world rotation
  for (int j = 0; j < human_skeleton().joint_count(); ++j) {
    const int parent = human_skeleton().parent(j);
    const Eigen::Matrix3d local = pose.rotations[j].cast<double>();
    world[j] = parent < 0 ? local : Eigen::Matrix3d(world[parent] * local);
  }
  const auto count = static_cast<std::size_t>(bone_count());
  std::vector<Eigen::Quaterniond> local(count);
  for (std::size_t b = 0; b < count; ++b) {
    const int parent = parents_[b];
    const Eigen::Matrix3d& own = world[region_[b]];
    local[b] = Eigen::Quaterniond(parent < 0 ? own : Eigen::Matrix3d(world[region_[parent]].transpose() * own));
  }
  for (const std::vector<int>& chain : bend_chains_) {
    const Eigen::Quaterniond share = fraction_of(local[chain.front()], 1.0 / static_cast<double>(chain.size()));
    for (const int b : chain) local[b] = share;  // the others were the identity
  }
  for (const Twist& twist : twists_) {
    const Eigen::Quaterniond half = fraction_of(twist_about(local[twist.from], twist_axes_[twist.axis]), 0.5);
    // The chain's end keeps its world rotation: what `into` gains, `from` gives.
    if (parents_[twist.into] == twist.from) {
      local[twist.from] = local[twist.from] * half.inverse();
      local[twist.into] = half * local[twist.into];
    } else {
      local[twist.into] = local[twist.into] * half;
      local[twist.from] = half.inverse() * local[twist.from];
    }
  }
  std::vector<Eigen::Matrix3d> rotations(count);
  for (std::size_t b = 0; b < count; ++b) {
    rotations[b] = local[b].normalized().toRotationMatrix();
    if (perturbation_degrees > 0.0f) rotations[b] = rotations[b] * random_turn(perturbation_degrees, random);
  }
  return rotations;
}

PosedBody MakeHumanNativeSkinning::posed(const ShapedBody& body, const std::vector<Eigen::Matrix3d>& bone_rotations) const {
  const auto count = static_cast<std::size_t>(bone_count());
  if (bone_rotations.size() != count || static_cast<std::size_t>(body.bone_heads.rows()) != count) {
    throw InvalidInputError(fmt::format("native skinning: expected {} bones, got {} rotations and {} heads", count, bone_rotations.size(), body.bone_heads.rows()));
  }
  if (body.vertices.rows() + 1 != static_cast<Eigen::Index>(weight_offsets_.size())) {
    throw InvalidInputError("native skinning: the body's vertex count differs from the skinning's");
  }
  std::vector<Eigen::Matrix3d> world(count);
  std::vector<Eigen::Vector3d> head(count), posed_head(count);
  for (std::size_t b = 0; b < count; ++b) {
    head[b] = body.bone_heads.row(static_cast<Eigen::Index>(b)).transpose().cast<double>();
    const int parent = parents_[b];
    if (parent < 0) {
      world[b] = bone_rotations[b];
      posed_head[b] = head[b];
    } else {
      world[b] = world[parent] * bone_rotations[b];
      posed_head[b] = posed_head[parent] + world[parent] * (head[b] - head[parent]);
    }
  }
  PosedBody posed;
  posed.vertices.resize(body.vertices.rows(), 3);
  for (Eigen::Index v = 0; v < body.vertices.rows(); ++v) {
    const Eigen::Vector3d rest = body.vertices.row(v).transpose().cast<double>();
    Eigen::Vector3d out = Eigen::Vector3d::Zero();
    for (std::int32_t e = weight_offsets_[v]; e < weight_offsets_[v + 1]; ++e) {
      const auto b = static_cast<std::size_t>(weight_bones_[e]);
      out += weight_values_[e] * (world[b] * (rest - head[b]) + posed_head[b]);
    }
    posed.vertices.row(v) = out.transpose().cast<float>();
  }
  posed.joints = JointPositions::Zero(human_skeleton().joint_count(), 3);
  for (int j = 0; j < human_skeleton().joint_count(); ++j) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const int b : position_bones_[j]) sum += posed_head[b];
    posed.joints.row(j) = (sum / static_cast<double>(position_bones_[j].size())).transpose().cast<float>();
  }
  return posed;
}

}  // namespace skinpose
