#pragma once
/// \file lbs.h
/// Linear blend skinning over a joint tree with world-aligned joint frames (SMPL's way):
/// G_j = G_parent(j) · [R_j | J_j − J_parent(j)],  A_j = G_j · [I | −J_j],
/// v' = Σ_k w_k · A_{j_k} · v.

#include <vector>

#include <Eigen/Core>

#include "skinpose/mesh/rig.h"

namespace skinpose {

/// The skinning matrices A_j [J] that take rest-pose points to posed ones (accumulated in
/// double, so the rest pose gives exact identities).
///   joints  [J,3] rest positions;  parents [J] with parents before children
///   local_rotations  [J] world-aligned local rotations
///   translation  added to the root (the whole body moves)
Transforms skinning_transforms(const JointPositions& joints, const std::vector<int>& parents,
                               const std::vector<Eigen::Matrix3f>& local_rotations,
                               const Eigen::Vector3f& translation = Eigen::Vector3f::Zero());

/// Posed joint positions [J,3]: A_j applied to the rest joint J_j.
JointPositions posed_joints(const JointPositions& joints, const Transforms& transforms);

/// The farthest any joint of `rest` [J,3] sits from where its parent's transform carries it,
/// in the joints' units: 0 for an articulated pose (skinning_transforms'), whose bones keep
/// their lengths.
float joint_gap(const Transforms& transforms, const JointPositions& rest, const std::vector<int>& parents);

/// Blends the transforms per vertex.
///   vertices [V,3]; vertex_joints / vertex_weights [V,K] (rows summing to 1) → posed [V,3]
/// Computed as v + Σ w_k (A_k v − v), which equals Σ w_k A_k v for normalised weights and
/// leaves a vertex bit-exactly in place wherever its transforms are the identity.
Vertices skin_vertices(const Vertices& vertices, const JointIndices& vertex_joints, const JointWeights& vertex_weights,
                       const Transforms& transforms);

}  // namespace skinpose
