#pragma once
/// \file pose_transfer.h
/// The main job: the source mesh in the reference's pose, keeping the source's vertices,
/// faces and scale. Both meshes are rigged; the transfer network poses the source at network
/// resolution; the result reaches every source vertex as LBS with per-joint rigid transforms
/// fitted to the network's output (weighted Kabsch, skinning_fit.h) plus the network's
/// residual over that LBS, carried by SubsetInterpolator. Where every vertex was kept (a mesh
/// at the network resolution) the result is the network's output exactly. The result's
/// bounding-box centre is the source's: the networks work on centred meshes.

#include "skinpose/body/lbs.h"
#include "skinpose/mesh/rig.h"
#include "skinpose/nn/skinpose_model.h"

namespace skinpose {

struct PoseTransferResult {
  Mesh posed;              ///< the source's topology in the reference's pose
  Rig source_rig;          ///< predicted, at every source vertex, source frame
  Rig reference_rig;       ///< predicted, at every reference vertex
  Transforms transforms;   ///< [J] source rest → posed, source frame (the rig's pose)
};

/// `source_name`, `reference_name` prefix errors (file names, usually).
PoseTransferResult transfer_pose(SkinposeModel& model, const Mesh& source, const Mesh& reference, const std::string& source_name = "source",
                                 const std::string& reference_name = "reference");

}  // namespace skinpose
