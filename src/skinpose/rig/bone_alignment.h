#pragma once
/// \file bone_alignment.h
/// Skinning transforms that pose one skeleton like another from joint positions alone, the
/// way Yang et al. (2023) and the seed's N(D) baseline compute "the transformation matrix
/// between two skeletons": each joint's world rotation turns its bones (joint → children)
/// from the source's directions onto the reference's, root first, each joint starting from
/// its parent's rotation. One bone leaves the twist about it undetermined (the smallest
/// rotation is taken, so twist is inherited from the parent); several bones (pelvis,
/// spine top) fix it by a least-squares (Kabsch) fit. Leaves keep their parent's rotation.
/// The source keeps its own bone lengths: posed joints follow from forward kinematics with
/// the root staying where it is.

#include <vector>

#include "skinpose/rig/lbs.h"
#include "skinpose/mesh/rig.h"

namespace skinpose {

/// World rotations R_j [J] that align the source's bones with the reference's.
///   source, reference [J,3]; parents [J], parents before children
std::vector<Eigen::Matrix3f> bone_aligning_rotations(const JointPositions& source, const JointPositions& reference,
                                                     const std::vector<int>& parents);

/// Skinning transforms A_j [J] (for skin_vertices) with A_j(v) = R_j (v − s_j) + p_j, where
/// p is the source skeleton posed by forward kinematics with R.
Transforms bone_aligning_transforms(const JointPositions& source, const JointPositions& reference, const std::vector<int>& parents);

}  // namespace skinpose
