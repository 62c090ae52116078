#pragma once
/// \file skinning_fit.h
/// Per-joint rigid transforms that explain a deformation of skinned points: for each joint,
/// the rotation and translation best mapping the rest points onto the deformed ones,
/// weighting each point by its skinning weight for that joint (weighted Kabsch). Applied by
/// LBS to other points of the same surface, they carry a deformation known at a few points to
/// all of them.

#include <vector>

#include "skinpose/body/lbs.h"
#include "skinpose/mesh/mesh.h"

namespace skinpose {

/// Fits A_j [J] with A_j(rest_k) ≈ deformed_k where joint j matters.
///   rest, deformed [K,3]; vertex_joints / vertex_weights [K,S]; parents [J] (parents first)
/// A joint whose total weight is below `min_weight` (too few points to fix a rotation) takes
/// its parent's transform (the identity at the root).
Transforms fit_joint_transforms(const Vertices& rest, const Vertices& deformed, const JointIndices& vertex_joints,
                                const JointWeights& vertex_weights, const std::vector<int>& parents, float min_weight = 0.5f);

}  // namespace skinpose
