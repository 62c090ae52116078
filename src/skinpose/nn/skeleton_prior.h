#pragma once
/// \file skeleton_prior.h
/// Ours: the transfer network's starting point (NetworkConfig::transfer_prior). The source's
/// vertices posed by linear blend skinning with its predicted weights and the bone-aligning
/// transforms between the predicted source and reference skeletons — the seed's N(D)
/// baseline, computed in-network on batches — so that the decoder learns a correction to
/// skeleton LBS (twist, blend-shape-like detail) rather than the whole deformation.
/// The same construction as body/bone_alignment.h (tests compare them), in tensors.

#include <vector>

#include <ATen/Tensor.h>

namespace skinpose {

/// World rotations [B,J,3,3] turning each joint's bones from the source's directions onto the
/// reference's, root first (one bone: the smallest rotation; several: Kabsch; a leaf: its
/// parent's).   source_joints, reference_joints [B,J,3]
at::Tensor bone_aligning_rotations(const at::Tensor& source_joints, const at::Tensor& reference_joints, const std::vector<int>& parents);

/// The source posed by LBS with the bone-aligning transforms (the root stays in place, the
/// source keeps its bone lengths). No gradient flows through it.
///   vertices [B,V,3], weights [B,V,J], joints [B,J,3] → [B,V,3]
at::Tensor skeleton_lbs(const at::Tensor& vertices, const at::Tensor& weights, const at::Tensor& source_joints, const at::Tensor& reference_joints,
                        const std::vector<int>& parents);

}  // namespace skinpose
