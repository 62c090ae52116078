#pragma once
/// \file limb_directions.h
/// Where a character's limbs point, read from its own skin: the measure of the
/// cross-character benchmark (cross_characters.h), which has no ground-truth mesh. A limb is
/// the vertices the file's skin binds mostly to the limb's bones, found by the bones' names
/// (joint_names.h); its rest direction runs from the limb's first joint to those vertices'
/// centre. In a pose, the limb points where the rigid fit of its vertices from rest to that
/// pose (Kabsch) turns its rest direction. Result and reference are measured alike, each
/// from its own file's skin, so two characters that share nothing compare limb by limb.

#include <array>
#include <optional>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "skinpose/mesh/mesh.h"

namespace skinpose {

enum class Limb { left_upper_arm, left_forearm, right_upper_arm, right_forearm, left_thigh, left_shin, right_thigh, right_shin, spine, head };
inline constexpr int kLimbCount = 10;

std::string_view limb_name(Limb limb);

/// [J] the limb each of the skin's joints moves, by its name and its parents': "UpperArm",
/// "arm" (minetest's whole arm, Mixamo's upper arm), "ForeArm", "lowerarm", an "elbow" below
/// an upper arm; "thigh", "UpLeg", a "hip" with a side; "calf", "shin", a "knee" or "leg"
/// below a thigh (0 A.D.'s and Mixamo's shins), else a "leg" is the thigh (minetest's whole
/// leg); "spine", "chest", "torso", "body" (minetest's trunk); "neck", "head", and every joint
/// below a head (the face). Arms and legs need a side. Hands, feet, shoulders, the pelvis,
/// props: none.
std::vector<std::optional<Limb>> joint_limbs(const Skin& skin);

struct LimbBinding {
  std::vector<int> vertices;           ///< bound mostly (weight ≥ ½) to the limb's joints; empty: no such limb
  Eigen::Vector3d rest_direction{0, 0, 0};  ///< unit, in the mesh's file axes
};
using LimbBindings = std::array<LimbBinding, kLimbCount>;

/// The limbs of `rest`, a mesh with its skin in the pose the skin binds. A limb is left
/// empty where it has fewer than three vertices, or its vertices' centre lies on its joint.
/// Throws InvalidInputError naming `name` when the mesh has no skin.
LimbBindings bind_limbs(const Mesh& rest, std::string_view name);

/// Unit directions, in file axes, of the bound limbs of `posed` (rest's vertices moved).
using LimbDirections = std::array<std::optional<Eigen::Vector3d>, kLimbCount>;
LimbDirections limb_directions(const LimbBindings& limbs, const Vertices& rest, const Vertices& posed);

/// The same directions turned by `rotation` (into a shared frame, say).
LimbDirections rotated(const LimbDirections& directions, const Eigen::Matrix3d& rotation);

/// The mean angle in degrees between the limbs both have, and how many they share.
struct LimbAgreement {
  double degrees = 0;
  int limbs = 0;
};
LimbAgreement limb_agreement(const LimbDirections& a, const LimbDirections& b);

}  // namespace skinpose
