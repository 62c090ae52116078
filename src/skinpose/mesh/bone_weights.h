#pragma once
/// \file bone_weights.h
/// Skinning weights computed from a closed surface and its bones, for a body that comes
/// without any (the procedural quadruped), by two unrelated methods, so that a test protocol
/// can skin with the one training never saw:
/// - bone heat (Baran and Popović's Pinocchio): each bone's weight is the steady state of
///   heat flowing from it into the surface, (L + M H) w_b = M H p_b, with L the cotangent
///   Laplacian, M the vertex areas, p_b = 1 where b is the nearest bone and H = 1/d² for the
///   distance d to it;
/// - geodesic falloff: each bone owns the vertices it is nearest to, and its weight elsewhere
///   falls off as a Gaussian of the geodesic (edge-path) distance to them, over a width set
///   by the local thickness of the body.
/// Both keep each vertex's `influences` largest weights, renormalised.

#include <vector>

#include <Eigen/Core>

#include "skinpose/mesh/mesh.h"

namespace skinpose {

/// The segment a joint's weight follows: from the joint to the end of its bone.
struct Bone {
  Eigen::Vector3f start;
  Eigen::Vector3f end;
};

struct BoneWeights {
  JointIndices joints;   ///< [V,K] bone of each slot (unused slots 0)
  JointWeights weights;  ///< [V,K] rows sum to 1, unused slots 0
};

/// Distance from `point` to the segment.
float distance_to_bone(const Eigen::Vector3f& point, const Bone& bone);

/// Throws InvalidInputError for an empty mesh or bone list, or influences < 1.
BoneWeights heat_bone_weights(const Mesh& mesh, const std::vector<Bone>& bones, int influences = 4);
BoneWeights geodesic_bone_weights(const Mesh& mesh, const std::vector<Bone>& bones, int influences = 4);

}  // namespace skinpose
