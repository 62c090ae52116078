#pragma once
/// \file skinning_fit.h
/// Per-joint rigid transforms that explain a deformation of skinned points: for each joint,
/// the rotation and translation best mapping the rest points onto the deformed ones,
/// weighting each point by its skinning weight for that joint (weighted Kabsch). Applied by
/// LBS to other points of the same surface, they carry a deformation known at a few points to
/// all of them.

#include <vector>

#include "skinpose/rig/lbs.h"
#include "skinpose/mesh/mesh.h"

namespace skinpose {

/// Fits A_j [J] with A_j(rest_k) ≈ deformed_k where joint j matters.
///   rest, deformed [K,3]; vertex_joints / vertex_weights [K,S]; parents [J] (parents first)
/// A joint whose total weight is below `min_weight` (too few points to fix a rotation) takes
/// its parent's transform (the identity at the root).
Transforms fit_joint_transforms(const Vertices& rest, const Vertices& deformed, const JointIndices& vertex_joints,
                                const JointWeights& vertex_weights, const std::vector<int>& parents, float min_weight = 0.5f);

/// What articulated LBS needs to reproduce a deformation: world-aligned local rotations [J]
/// and the root's translation (lbs.h's skinning_transforms), so that joints stay joined.
struct ArticulatedPose {
  std::vector<Eigen::Matrix3f> local_rotations;
  Eigen::Vector3f translation = Eigen::Vector3f::Zero();
};

/// Fits an articulated pose to deformed skinned points, from the root down: the root's
/// rotation and translation as fit_joint_transforms does, then each joint's rotation about
/// where its parent has put it (the weighted Kabsch of its points about that fixed pivot).
///   rest, deformed [K,3]; vertex_joints / vertex_weights [K,S]; joints [J,3] rest positions;
///   parents [J] (parents first, one root). Joints under `min_weight` turn with their parent.
ArticulatedPose fit_articulated_pose(const Vertices& rest, const Vertices& deformed, const JointIndices& vertex_joints, const JointWeights& vertex_weights,
                                     const JointPositions& joints, const std::vector<int>& parents, float min_weight = 0.5f);

}  // namespace skinpose
