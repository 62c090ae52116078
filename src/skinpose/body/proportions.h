#pragma once
/// \file proportions.h
/// Bodies of other proportions than the body model makes: each joint's region scaled about
/// its joint (a big head, short legs, long arms; an animal's long neck, short tail or big
/// ears), and a limb's girth apart from its length (a game figure's square limbs, a toy's
/// stubby arms), as stylised characters are built (game figures, toys, cartoon builds;
/// docs/real_characters.md) and as animals differ beyond the species a model blends
/// (docs/animals.md). The rest shape
/// is deformed through the model's own skinning weights, so the surface stays smooth where
/// two regions meet, and each joint moves with its parent's scaled bone, so the rig stays
/// the shape's: posing a restyled body by LBS or natively works as for any other shape.

#include <string>
#include <vector>

#include "skinpose/body/body_model.h"
#include "skinpose/rig/skeleton.h"
#include "skinpose/util/random.h"

namespace skinpose {

struct Proportions {
  /// [J] each joint's region scaled by this about the joint; 1 everywhere is the model's body
  std::vector<float> scales;
  /// [J] and further across its bone (bone_axes below) by this, its length kept: a limb of
  /// the same length made thicker or thinner. Empty (or 1) keeps each region's shape.
  std::vector<float> thickness;
  static Proportions natural(int joint_count) { return {std::vector<float>(static_cast<std::size_t>(joint_count), 1.0f), {}}; }
};

/// Joints whose regions scale together (a part of the body, both sides), and the range of
/// its scale as powers of the largest: within [max_scale^lowest, max_scale^highest].
struct ScaledPart {
  std::vector<std::string> joints;
  float lowest = -1.0f, highest = 1.0f;
  bool jittered = true;  ///< each joint's scale then jittered by up to 5 %, so the sides differ a little
  bool limb = false;     ///< its girth may be drawn apart from its length (`max_thickness`)
};

/// The parts a skeleton's bodies are restyled by; empty for a skeleton without them (a
/// user's SMAL file), whose bodies keep their proportions.
///  - human: the legs, the feet, the trunk, the neck, the collars, the arms and the hands,
///    and the head within [1/√max_scale, max_scale²], not jittered (stylised figures' heads
///    are mostly large);
///  - quadruped: the trunk (within [1/√max_scale, √max_scale]), the neck, the head with its
///    jaw, the ears, the front legs, the hind legs, the feet and the tail (within
///    [max_scale⁻², max_scale]: tails run from bobbed to long).
/// The limbs are the human's legs and arms and the quadruped's legs, neck and tail.
const std::vector<ScaledPart>& scaled_parts(const Skeleton& skeleton);

/// A scale per part of scaled_parts(skeleton), log-uniform within its range (then jittered
/// per joint where the part is); natural for a skeleton without parts. With `max_thickness`
/// above 1, each limb's thickness is drawn too, log-uniform within [1/√max_thickness,
/// max_thickness] and alike on both sides (stylised limbs are mostly thick: minetest's are
/// about twice MakeHuman's girth for their length); at 1 nothing more is drawn, so the
/// scales are those drawn without it.
Proportions sample_proportions(Random& random, const Skeleton& skeleton, float max_scale, float max_thickness = 1.0f);

/// [J,3] the unit axis of each joint's bone in `joints`: towards its only child, or from its
/// parent for a joint without children; zero where a joint has several children (a pelvis, a
/// chest), whose region has no one axis and keeps its shape.
JointPositions bone_axes(const JointPositions& joints, const std::vector<int>& parents);

/// `body` with vertex v at Σ_k w_vk (q_j + s_j A_j (v − p_j)) over its joints j =
/// vertex_joints(v, k): p the rest joints, s the scales, A_j = t_j I + (1 − t_j) a_j a_jᵀ
/// with t the thickness and a the bone axes, q_j = q_parent + s_parent (p_j − p_parent) the
/// new joints (the root stays). The bone heads of a full native rig move as their nearest
/// vertex's blend moves them.
///   parents [J]; vertex_joints / vertex_weights [V,K] the model's skinning
ShapedBody restyled(const ShapedBody& body, const Proportions& proportions, const std::vector<int>& parents, const JointIndices& vertex_joints,
                    const JointWeights& vertex_weights);

}  // namespace skinpose
