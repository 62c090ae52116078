#pragma once
/// \file pose_transfer.h
/// The main job: the source mesh in the reference's pose, keeping the source's vertices,
/// faces and scale. Both meshes are rigged; the transfer network poses the source at network
/// resolution; the result reaches every source vertex as LBS with per-joint rigid transforms
/// fitted to the network's output (weighted Kabsch, skinning_fit.h) plus the network's
/// residual over that LBS, carried by SubsetInterpolator. Where every vertex was kept (a mesh
/// at the network resolution) the result is the network's output exactly. Each mesh is put
/// in the networks' frame first (user_frame.h: axes, units from its area, centre) and the
/// result goes back to the source's; its bounding-box centre is the source's, as the
/// networks work on centred meshes.

#include "skinpose/body/lbs.h"
#include "skinpose/mesh/canonical_frame.h"
#include "skinpose/mesh/rig.h"
#include "skinpose/nn/skinpose_model.h"

namespace skinpose {

struct PoseTransferResult {
  Mesh posed;              ///< the source's topology in the reference's pose
  Rig source_rig;          ///< predicted, at every source vertex, in the source's file frame
  Rig reference_rig;       ///< predicted, at every reference vertex, in the reference's
  Transforms transforms;   ///< [J] source → posed, in the source's file frame (the rig's pose)
};

struct PoseTransferOptions {
  FrameOptions source_frame, reference_frame;
  std::string source_name = "source", reference_name = "reference";  ///< prefix errors (file names)
};

PoseTransferResult transfer_pose(SkinposeModel& model, const Mesh& source, const Mesh& reference, const PoseTransferOptions& options = {});

}  // namespace skinpose
