#include "skinpose/rig/human_bones.h"

#include <algorithm>
#include <functional>
#include <initializer_list>
#include <string>
#include <string_view>

#include <Eigen/LU>

#include "skinpose/mesh/joint_names.h"
#include "skinpose/rig/skeleton.h"

namespace skinpose {

namespace {

// Our joints (docs/design.md §3); a right joint is its left one + 1.
constexpr int kPelvis = 0, kLeftHip = 1, kSpine1 = 3, kLeftKnee = 4, kSpine2 = 6, kLeftAnkle = 7, kSpine3 = 9, kLeftFoot = 10, kNeck = 12,
              kLeftCollar = 13, kHead = 15, kLeftShoulder = 16, kLeftElbow = 18, kLeftWrist = 20, kLeftHand = 22;
/// What a bone is before the spine's bones are shared out: one of our joints, a spine bone,
/// or nothing of ours (its weight goes to its parent's joint).
constexpr int kSpineBone = -2, kInherit = -1;

/// Where a hand the file lacks sits past the wrist, as a share of the forearm; a foot's
/// ball, as a share of the way from the ankle to the toes' tip.
constexpr float kHandReach = 0.4f, kBallReach = 0.65f;

bool holds(const std::string& squashed, std::initializer_list<std::string_view> words) {
  return std::any_of(words.begin(), words.end(), [&](std::string_view word) { return squashed.find(word) != std::string::npos; });
}

bool has_token(const std::vector<std::string>& tokens, std::string_view word) {
  return std::find(tokens.begin(), tokens.end(), word) != tokens.end();
}

bool is_either(int kind, int left) { return kind == left || kind == left + 1; }

/// The kind of a bone named `name` whose parent is of kind `parent` (kInherit at a root).
int bone_kind(const std::string& name, int parent) {
  const std::vector<std::string> tokens = name_tokens(name);
  std::string squashed;
  for (const std::string& token : tokens) squashed += token;
  if (parent == kHead || is_either(parent, kLeftHand)) return kInherit;  // the face, the fingers' joints
  const JointSide side = side_of(tokens);
  if (side != JointSide::none) {
    const auto sided = [&](int left) { return side == JointSide::left ? left : left + 1; };
    if (holds(squashed, {"finger", "thumb", "index", "middle", "ring", "pinky"})) return sided(kLeftHand);
    // Below its own joint, a name is the next one down (ours: "left_wrist" then "left_hand").
    if (holds(squashed, {"hand", "wrist", "palm"})) return sided(is_either(parent, kLeftWrist) ? kLeftHand : kLeftWrist);
    if (holds(squashed, {"forearm", "lowerarm", "ulna"}) || (is_either(parent, kLeftShoulder) && (has_token(tokens, "elbow") || has_token(tokens, "arm")))) {
      return sided(kLeftElbow);
    }
    if (holds(squashed, {"upperarm", "humerus"}) || has_token(tokens, "arm")) return sided(kLeftShoulder);
    if (holds(squashed, {"clavicle", "collar", "shoulder"})) return sided(is_either(parent, kLeftCollar) ? kLeftShoulder : kLeftCollar);
    if (holds(squashed, {"toe", "ball"})) return sided(kLeftFoot);
    if (holds(squashed, {"foot", "ankle"})) return sided(is_either(parent, kLeftAnkle) ? kLeftFoot : kLeftAnkle);
    if (holds(squashed, {"calf", "shin", "lowerleg", "tibia"}) || (is_either(parent, kLeftHip) && (has_token(tokens, "knee") || has_token(tokens, "leg")))) {
      return sided(kLeftKnee);
    }
    if (holds(squashed, {"thigh", "upleg", "upperleg", "femur"}) || has_token(tokens, "hip") || has_token(tokens, "leg")) return sided(kLeftHip);
    return kInherit;
  }
  if (holds(squashed, {"head", "skull"})) return kHead;
  if (holds(squashed, {"neck"})) return kNeck;
  if (holds(squashed, {"spine", "chest", "torso", "abdomen", "belly", "waist"})) return kSpineBone;
  if (holds(squashed, {"pelvis", "hips"}) || has_token(tokens, "hip")) return kPelvis;
  return kInherit;
}

/// The bones' ancestors, each bone's list from its parent up to its root.
std::vector<int> ancestors(const Skin& skin, int bone) {
  std::vector<int> out;
  for (int a = skin.joint_parents[static_cast<std::size_t>(bone)]; a >= 0 && static_cast<int>(out.size()) < skin.joint_count();
       a = skin.joint_parents[static_cast<std::size_t>(a)]) {
    out.push_back(a);
  }
  return out;
}

Eigen::Vector3f bone_origin(const Skin& skin, int bone) {
  return skin.inverse_bind_matrices[static_cast<std::size_t>(bone)].inverse().block<3, 1>(0, 3);
}

}  // namespace

std::optional<HumanBones> human_bones(const Skin& skin) {
  const int bones = skin.joint_count();
  if (bones == 0 || static_cast<int>(skin.joint_parents.size()) != bones || static_cast<int>(skin.inverse_bind_matrices.size()) != bones) return std::nullopt;
  if (std::any_of(skin.joint_parents.begin(), skin.joint_parents.end(), [&](int parent) { return parent >= bones; })) return std::nullopt;
  // Kinds, parents first (a parent listed after its child is classified on the way).
  std::vector<int> kind(static_cast<std::size_t>(bones), kInherit), state(static_cast<std::size_t>(bones), 0);  // state 1: on the way, 2: done
  const std::function<void(int)> classify = [&](int b) {
    if (state[static_cast<std::size_t>(b)] != 0) return;
    state[static_cast<std::size_t>(b)] = 1;
    const int parent = skin.joint_parents[static_cast<std::size_t>(b)];
    int parent_kind = kInherit;
    if (parent >= 0 && parent < bones) {
      classify(parent);
      if (state[static_cast<std::size_t>(parent)] == 2) parent_kind = kind[static_cast<std::size_t>(parent)];
    }
    const int own = bone_kind(skin.joint_names[static_cast<std::size_t>(b)], parent_kind);
    // A bone of no kind of its own is its parent's kind, but a spine bone's prop stays none:
    // which joint a spine bone is is decided below, and the prop follows it there.
    kind[static_cast<std::size_t>(b)] = own == kInherit && parent_kind != kSpineBone ? parent_kind : own;
    state[static_cast<std::size_t>(b)] = 2;
  };
  for (int b = 0; b < bones; ++b) classify(b);

  const auto depth = [&](int b) { return ancestors(skin, b).size(); };
  HumanBones out;
  out.bone_of_joint.fill(-1);
  // Each joint is its highest bone of that kind (a twist bone below an upper arm is not the shoulder).
  for (int b = 0; b < bones; ++b) {
    const int k = kind[static_cast<std::size_t>(b)];
    if (k < 0) continue;
    int& bone = out.bone_of_joint[static_cast<std::size_t>(k)];
    if (bone < 0 || depth(b) < depth(bone)) bone = b;
  }
  for (const int left : {kLeftHip, kLeftShoulder}) {
    if (out.bone_of_joint[static_cast<std::size_t>(left)] < 0 || out.bone_of_joint[static_cast<std::size_t>(left + 1)] < 0) return std::nullopt;
  }
  if (out.bone_of_joint[kHead] < 0) {
    // No bone named for the head (BCN's chain is Root_Neck_T, Root_Neck_H, Neck, and its
    // face hangs from the last): the deepest of a chain of neck bones is the head.
    int deepest = -1;
    for (int b = 0; b < bones; ++b) {
      if (kind[static_cast<std::size_t>(b)] != kNeck || b == out.bone_of_joint[kNeck]) continue;
      const int parent = skin.joint_parents[static_cast<std::size_t>(b)];
      const bool named = parent >= 0 && bone_kind(skin.joint_names[static_cast<std::size_t>(b)], kNeck) == kNeck;
      if (named && (deepest < 0 || depth(b) > depth(deepest))) deepest = b;
    }
    if (deepest >= 0) {
      out.bone_of_joint[kHead] = deepest;
      for (int b = 0; b < bones; ++b) {  // it and what hangs from it
        const std::vector<int> above = ancestors(skin, b);
        if (b == deepest || (kind[static_cast<std::size_t>(b)] == kNeck && std::find(above.begin(), above.end(), deepest) != above.end())) {
          kind[static_cast<std::size_t>(b)] = kHead;
        }
      }
    }
  }
  const int head = out.bone_of_joint[kHead];
  if (head < 0) return std::nullopt;
  // The spine: its bones on the way from the head to the root, shared out from the bottom.
  std::vector<int> path = ancestors(skin, head);
  std::reverse(path.begin(), path.end());  // root first
  std::vector<int> spine;
  for (const int b : path) {
    if (kind[static_cast<std::size_t>(b)] == kSpineBone) spine.push_back(b);
  }
  const auto n = spine.size();
  if (n >= 1) out.bone_of_joint[kSpine1] = spine.front();
  if (n >= 2) out.bone_of_joint[kSpine3] = spine.back();
  if (n >= 3) out.bone_of_joint[kSpine2] = spine[n / 2];
  for (const int joint : {kSpine1, kSpine2, kSpine3}) {
    if (out.bone_of_joint[static_cast<std::size_t>(joint)] >= 0) kind[static_cast<std::size_t>(out.bone_of_joint[static_cast<std::size_t>(joint)])] = joint;
  }
  // A pelvis no bone is named for: the root the hips share, where it is nothing else of ours.
  if (out.bone_of_joint[kPelvis] < 0) {
    std::vector<int> left = ancestors(skin, out.bone_of_joint[kLeftHip]);
    const std::vector<int> right = ancestors(skin, out.bone_of_joint[kLeftHip + 1]);
    for (const int a : left) {
      if (std::find(right.begin(), right.end(), a) != right.end()) {
        if (kind[static_cast<std::size_t>(a)] == kInherit) out.bone_of_joint[kPelvis] = a, kind[static_cast<std::size_t>(a)] = kPelvis;
        break;
      }
    }
  }
  // Each bone's weight: its own joint, else its nearest ancestor's, else the pelvis's.
  out.joint_of_bone.assign(static_cast<std::size_t>(bones), -1);
  const std::function<int(int)> joint_of = [&](int b) {
    int& joint = out.joint_of_bone[static_cast<std::size_t>(b)];
    if (joint >= 0) return joint;
    const int k = kind[static_cast<std::size_t>(b)];
    if (k >= 0 && out.bone_of_joint[static_cast<std::size_t>(k)] >= 0) return joint = k;
    const int parent = skin.joint_parents[static_cast<std::size_t>(b)];
    joint = kPelvis;  // a cycle ends here
    return joint = parent >= 0 && parent < bones ? joint_of(parent) : kPelvis;
  };
  for (int b = 0; b < bones; ++b) joint_of(b);
  return out;
}

std::optional<Rig> human_rig(const Mesh& mesh, const HumanBones& bones) {
  const Skin& skin = *mesh.skin;
  const Skeleton& skeleton = human_skeleton();
  Rig rig;
  rig.joint_names = skeleton.joint_names();
  rig.joint_parents = skeleton.joint_parents();
  // Weights summed per joint, the four largest kept.
  const Eigen::Index vertices = mesh.vertices.rows();
  Eigen::MatrixXf dense = Eigen::MatrixXf::Zero(vertices, kHumanJointCount);
  for (Eigen::Index v = 0; v < vertices; ++v) {
    for (Eigen::Index k = 0; k < skin.vertex_weights.cols(); ++k) {
      const int bone = skin.vertex_joints(v, k);
      const float weight = skin.vertex_weights(v, k);
      if (weight > 0.0f && bone >= 0 && bone < skin.joint_count()) dense(v, bones.joint_of_bone[static_cast<std::size_t>(bone)]) += weight;
    }
  }
  constexpr int kSlots = 4;
  rig.vertex_joints = JointIndices::Zero(vertices, kSlots);
  rig.vertex_weights = JointWeights::Zero(vertices, kSlots);
  for (Eigen::Index v = 0; v < vertices; ++v) {
    float total = 0;
    for (int slot = 0; slot < kSlots; ++slot) {
      Eigen::Index joint = 0;
      const float weight = dense.row(v).maxCoeff(&joint);
      if (!(weight > 0.0f)) break;
      rig.vertex_joints(v, slot) = static_cast<int>(joint);
      rig.vertex_weights(v, slot) = weight;
      total += weight;
      dense(v, joint) = 0.0f;
    }
    if (total > 0.0f) rig.vertex_weights.row(v) /= total;
    else rig.vertex_weights(v, 0) = 1.0f;  // unweighted: the pelvis (slot 0's joint is 0)
  }
  // Joints at their bones; the rest placed between and beyond them.
  rig.joints = JointPositions::Zero(kHumanJointCount, 3);
  std::array<bool, kHumanJointCount> placed{};
  for (int j = 0; j < kHumanJointCount; ++j) {
    if (const int bone = bones.bone_of_joint[static_cast<std::size_t>(j)]; bone >= 0) rig.joints.row(j) = bone_origin(skin, bone).transpose(), placed[static_cast<std::size_t>(j)] = true;
  }
  const auto at = [&](int j) -> Eigen::Vector3f { return rig.joints.row(j).transpose(); };
  const auto place = [&](int j, const Eigen::Vector3f& p) { rig.joints.row(j) = p.transpose(), placed[static_cast<std::size_t>(j)] = true; };
  if (!placed[kPelvis]) place(kPelvis, 0.5f * (at(kLeftHip) + at(kLeftHip + 1)));
  // The trunk from the pelvis to the head: a missing joint between the nearest placed ones.
  constexpr std::array<int, 6> trunk = {kPelvis, kSpine1, kSpine2, kSpine3, kNeck, kHead};
  for (std::size_t i = 1; i + 1 < trunk.size(); ++i) {
    if (placed[static_cast<std::size_t>(trunk[i])]) continue;
    std::size_t below = i - 1, above = i + 1;
    while (!placed[static_cast<std::size_t>(trunk[above])]) ++above;
    const float t = static_cast<float>(i - below) / static_cast<float>(above - below);
    place(trunk[i], (1.0f - t) * at(trunk[below]) + t * at(trunk[above]));
  }
  // The vertex of joint j's part farthest from `from`: a limb's tip.
  const auto tip_of = [&](int j, const Eigen::Vector3f& from) -> std::optional<Eigen::Vector3f> {
    std::optional<Eigen::Vector3f> tip;
    float farthest = -1;
    for (Eigen::Index v = 0; v < vertices; ++v) {
      Eigen::Index slot = 0;
      rig.vertex_weights.row(v).maxCoeff(&slot);
      if (rig.vertex_joints(v, slot) != j) continue;
      const Eigen::Vector3f p = mesh.vertices.row(v).transpose();
      if ((p - from).norm() > farthest) farthest = (p - from).norm(), tip = p;
    }
    return tip;
  };
  // A limb the file has whole (minetest's: one bone an arm or leg) gets its missing joints
  // along it, at a person's proportions of the way to its tip; its weights stay the file's,
  // so a rigid limb stays rigid.
  const auto along = [&](int first, std::initializer_list<std::pair<int, float>> joints) {
    const Eigen::Vector3f start = at(first);
    const std::optional<Eigen::Vector3f> tip = tip_of(first, start);
    if (!tip) return false;
    for (const auto& [j, share] : joints) {
      if (!placed[static_cast<std::size_t>(j)]) place(j, start + share * (*tip - start));
    }
    return true;
  };
  for (const int side : {0, 1}) {
    if (!placed[static_cast<std::size_t>(kLeftElbow + side)] && !along(kLeftShoulder + side, {{kLeftElbow + side, 0.45f}, {kLeftWrist + side, 0.8f}})) return std::nullopt;
    if (!placed[static_cast<std::size_t>(kLeftWrist + side)] && !along(kLeftElbow + side, {{kLeftWrist + side, 0.75f}})) return std::nullopt;
    if (!placed[static_cast<std::size_t>(kLeftKnee + side)] && !along(kLeftHip + side, {{kLeftKnee + side, 0.48f}, {kLeftAnkle + side, 0.9f}})) return std::nullopt;
    if (!placed[static_cast<std::size_t>(kLeftAnkle + side)] && !along(kLeftKnee + side, {{kLeftAnkle + side, 0.85f}})) return std::nullopt;
    if (!placed[static_cast<std::size_t>(kLeftCollar + side)]) place(kLeftCollar + side, 0.5f * (at(kSpine3) + at(kLeftShoulder + side)));
    if (!placed[static_cast<std::size_t>(kLeftHand + side)]) {
      place(kLeftHand + side, at(kLeftWrist + side) + kHandReach * (at(kLeftWrist + side) - at(kLeftElbow + side)));
    }
    if (!placed[static_cast<std::size_t>(kLeftFoot + side)]) {
      // The ball of the foot: most of the way to the toes' tip (the ankle's farthest vertex),
      // else a little past the ankle along the shin.
      const Eigen::Vector3f ankle = at(kLeftAnkle + side);
      const Eigen::Vector3f tip = tip_of(kLeftAnkle + side, ankle).value_or(ankle + 0.25f * (ankle - at(kLeftKnee + side)));
      place(kLeftFoot + side, ankle + kBallReach * (tip - ankle));
    }
  }
  return rig;
}

std::optional<Rig> human_rig(const Mesh& mesh) {
  if (!mesh.skin || mesh.skin->vertex_joints.rows() != mesh.vertices.rows() || mesh.skin->vertex_weights.rows() != mesh.vertices.rows()) return std::nullopt;
  const std::optional<HumanBones> bones = human_bones(*mesh.skin);
  return bones ? human_rig(mesh, *bones) : std::nullopt;
}

}  // namespace skinpose
