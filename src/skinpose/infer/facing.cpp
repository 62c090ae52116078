#include "skinpose/infer/facing.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "skinpose/infer/skeleton_rig.h"

namespace skinpose {

namespace {

// Each cue over its median size per side (as read minus turned round) on 64 native tuning
// pairs, weighted 3 : 2 : 2 for the legs' toes, knee and foot, 1 for the elbow: the weights
// and margin that best kept front-facing meshes on those and 60 generated tuning pairs.
constexpr double kToes = 1.87, kKnees = 67.1, kFeet = 9.74, kElbows = 20.8;

struct Side {
  int hip, knee, ankle, foot, shoulder, elbow, wrist;
};

std::optional<int> joint_named(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) return std::nullopt;
  return static_cast<int>(it - names.begin());
}

std::optional<Side> side(const std::vector<std::string>& names, const std::string& prefix) {
  std::array<int, 7> joints{};
  const std::array<const char*, 7> parts{"hip", "knee", "ankle", "foot", "shoulder", "elbow", "wrist"};
  for (std::size_t p = 0; p < parts.size(); ++p) {
    const std::optional<int> joint = joint_named(names, prefix + parts[p]);
    if (!joint) return std::nullopt;
    joints[p] = *joint;
  }
  return Side{joints[0], joints[1], joints[2], joints[3], joints[4], joints[5], joints[6]};
}

/// Whether the rig's trunk (pelvis to neck) is within 45° of the vertical: the turn is a
/// question for a body that stands, sits or kneels. A lying body's front points up or down,
/// and turning it about the vertical would only swap where its head and feet lie.
bool upright(const NetworkRig& rig, const std::vector<std::string>& names) {
  const std::optional<int> pelvis = joint_named(names, "pelvis"), neck = joint_named(names, "neck");
  if (!pelvis || !neck) return false;
  const Eigen::Vector3f trunk = (rig.joints.row(*neck) - rig.joints.row(*pelvis)).transpose();
  return trunk.y() > std::sqrt(0.5f) * trunk.norm();
}

}  // namespace

FacingCues facing_cues(const NetworkInput& mesh, const NetworkRig& rig, const std::vector<std::string>& joint_names) {
  FacingCues cues;
  const std::optional<Side> left = side(joint_names, "left_"), right = side(joint_names, "right_");
  if (!left || !right || mesh.vertex_count() == 0) return cues;
  const FeatureMatrix& v = mesh.vertices;
  const double height = static_cast<double>(v.col(1).maxCoeff() - v.col(1).minCoeff());
  if (height <= 0) return cues;
  std::vector<int> dominant(static_cast<std::size_t>(v.rows()));
  for (Eigen::Index i = 0; i < v.rows(); ++i) rig.weights.row(i).maxCoeff(&dominant[static_cast<std::size_t>(i)]);
  auto joint = [&](int j) -> Eigen::Vector3d { return rig.joints.row(j).transpose().cast<double>(); };
  const std::array<Side, 2> sides{*left, *right};
  for (std::size_t k = 0; k < sides.size(); ++k) {
    const Side& s = sides[k];
    const Eigen::Vector3d toe_direction = joint(s.foot) - joint(s.ankle);
    const double toes = toe_direction.norm() > 0 ? toe_direction.normalized().z() : 0.0;
    // A knee bends backwards, so a bent one sits ahead of the hip-ankle line; an elbow the other way.
    const double knee = (joint(s.knee) - 0.5 * (joint(s.hip) + joint(s.ankle))).z() / height;
    const double elbow = -(joint(s.elbow) - 0.5 * (joint(s.shoulder) + joint(s.wrist))).z() / height;
    // The foot's surface (its vertices) reaches further forwards of the ankle than behind it.
    double reach = 0;
    int count = 0;
    for (Eigen::Index i = 0; i < v.rows(); ++i) {
      const int d = dominant[static_cast<std::size_t>(i)];
      if (d != s.foot && d != s.ankle) continue;
      reach += static_cast<double>(v(i, 2)) - joint(s.ankle).z();
      ++count;
    }
    const double foot = count > 0 ? reach / count / height : 0.0;
    cues.legs[k] = kToes * toes + kKnees * knee + kFeet * foot;
    cues.arms[k] = kElbows * elbow;
  }
  cues.found = true;
  return cues;
}

bool faces_away(const FacingCues& as_read, const FacingCues& turned) {
  if (!as_read.found || !turned.found) return false;
  // Turned round, the net calls the body's left side right: compare side by body side.
  const double left_leg = as_read.legs[0] - turned.legs[1], right_leg = as_read.legs[1] - turned.legs[0];
  const double evidence = left_leg + right_leg + as_read.arms[0] - turned.arms[1] + as_read.arms[1] - turned.arms[0];
  return evidence < -kFacingTurnMargin && left_leg < 0 && right_leg < 0;
}

std::vector<NetworkRig> rig_facing_forward(PoseNetworks& networks, const std::vector<PreparedMesh*>& all, bool detect_facing) {
  // Meshes with a skeleton rig take it; the others go through the network, in one batch.
  std::vector<NetworkRig> chosen(all.size());
  std::vector<PreparedMesh*> meshes;
  std::vector<std::size_t> slots;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (all[i]->skeleton_rig) chosen[i] = network_skeleton_rig(*all[i], networks.config().skeleton.joint_count());
    else meshes.push_back(all[i]), slots.push_back(i);
  }
  if (meshes.empty()) return chosen;
  std::vector<const NetworkInput*> inputs;
  for (const PreparedMesh* m : meshes) inputs.push_back(&m->network.input);
  if (!detect_facing) {
    std::vector<NetworkRig> rigs = networks.rig(inputs);
    for (std::size_t i = 0; i < meshes.size(); ++i) chosen[slots[i]] = std::move(rigs[i]);
    return chosen;
  }
  // The turned copies go through the same batch; their kNN and 1-rings do not change.
  std::vector<NetworkInput> turned(meshes.size());
  for (std::size_t i = 0; i < meshes.size(); ++i) {
    turned[i] = meshes[i]->network.input;
    turned[i].vertices = (turned[i].vertices * turn_around_rotation().transpose()).eval();
    inputs.push_back(&turned[i]);
  }
  std::vector<NetworkRig> rigs = networks.rig(inputs);
  const std::vector<std::string>& names = networks.config().skeleton.joint_names();
  for (std::size_t i = 0; i < meshes.size(); ++i) {
    NetworkRig& as_read = rigs[i];
    NetworkRig& turned_rig = rigs[i + meshes.size()];
    const bool decide = upright(as_read, names) && upright(turned_rig, names);
    if (decide && faces_away(facing_cues(meshes[i]->network.input, as_read, names), facing_cues(turned[i], turned_rig, names))) {
      turn_around(*meshes[i]);
      chosen[slots[i]] = std::move(turned_rig);
    } else {
      chosen[slots[i]] = std::move(as_read);
    }
  }
  return chosen;
}

}  // namespace skinpose
