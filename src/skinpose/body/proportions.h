#pragma once
/// \file proportions.h
/// Bodies of other proportions than the body model makes: each of the 24 joints' regions
/// scaled about its joint (a big head, short thick legs, long arms), as stylised characters
/// are built (game figures, toys, cartoon builds; docs/real_characters.md). The rest shape
/// is deformed through the model's own skinning weights, so the surface stays smooth where
/// two regions meet, and each joint moves with its parent's scaled bone, so the rig stays
/// the shape's: posing a restyled body by LBS or natively works as for any other shape.

#include <vector>

#include "skinpose/body/body_model.h"
#include "skinpose/body/skeleton.h"
#include "skinpose/util/random.h"

namespace skinpose {

struct Proportions {
  /// [J] each joint's region scaled by this about the joint; 1 everywhere is the model's body
  std::vector<float> scales;
  static Proportions natural(int joint_count) { return {std::vector<float>(static_cast<std::size_t>(joint_count), 1.0f)}; }
};

/// Human scales per part (the legs, the feet, the trunk, the neck, the collars, the arms and the
/// hands, log-uniform within [1/max_scale, max_scale], both sides alike then each jittered
/// by up to 5 %), and the head within [1/√max_scale, max_scale²]: stylised figures' heads
/// are mostly large.
Proportions sample_proportions(Random& random, float max_scale);

/// `body` with vertex v at Σ_k w_vk (q_j + s_j (v − p_j)) over its joints j = vertex_joints
/// (v, k): p the rest joints, s the scales, q_j = q_parent + s_parent (p_j − p_parent) the
/// new joints (the root stays). The bone heads of a full native rig move as their nearest
/// vertex's blend moves them.
///   parents [J]; vertex_joints / vertex_weights [V,K] the model's skinning
ShapedBody restyled(const ShapedBody& body, const Proportions& proportions, const std::vector<int>& parents, const JointIndices& vertex_joints,
                    const JointWeights& vertex_weights);

}  // namespace skinpose
