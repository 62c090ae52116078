#pragma once
/// \file human_bones.h
/// A file's own skeleton read as ours (docs/design.md §3), by its bones' names and tree: which
/// file bone is each of the 24 joints, and which joint each file bone's weight belongs to.
/// An artist's skin is the truth about its character's parts; where a file has one that names
/// the limbs, a transfer can use it instead of the rigging network's guess (infer/file_rig.h),
/// and training can learn from it (body/artist_body.h).
///
/// Names follow Mixamo ("mixamorig:LeftForeArm"), Unreal ("lowerarm_l"), 3ds Max's biped
/// ("Bip01 L Forearm"), Blender ("forearm.L") and 0 A.D. ("forearm_L"): joint_names.h splits
/// them into words. A joint the file lacks between two it has (a second spine bone, a neck,
/// a collar) is placed between them; hands and feet the file lacks are placed past the wrist
/// and towards the toes. Bones that are none of ours (props, twist helpers, the face) give
/// their weight to their nearest ancestor that is.

#include <array>
#include <optional>
#include <vector>

#include "skinpose/mesh/mesh.h"
#include "skinpose/mesh/rig.h"

namespace skinpose {

inline constexpr int kHumanJointCount = 24;

struct HumanBones {
  /// [24] the file bone that is each of our joints, −1 where the joint is placed between others
  std::array<int, kHumanJointCount> bone_of_joint{};
  /// [B] the joint each file bone's weight goes to
  std::vector<int> joint_of_bone;
};

/// The skin's bones as our 24 joints, or nullopt unless it names each hip and shoulder and
/// the head. A figure of whole arms and legs (one bone each) is read; its elbows, wrists,
/// knees and ankles are placed along them.
std::optional<HumanBones> human_bones(const Skin& skin);

/// The rig of `mesh` (its skin mapped by `bones`) in the pose its skin is bound in, which is
/// the pose its vertices show (every reader binds the skin so, io/): joints at the bones'
/// origins, each vertex's weights summed per joint and cut to the four largest. `mesh` must
/// have a skin; a vertex the skin leaves unweighted follows the pelvis. nullopt where a
/// limb whose joints must be placed along it binds no vertex.
std::optional<Rig> human_rig(const Mesh& mesh, const HumanBones& bones);

/// human_rig where the mesh's skin maps (human_bones), else nullopt.
std::optional<Rig> human_rig(const Mesh& mesh);

}  // namespace skinpose
