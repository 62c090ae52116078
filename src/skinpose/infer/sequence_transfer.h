#pragma once
/// \file sequence_transfer.h
/// Pose transfer for a whole motion: the source is rigged once, as read (a single transfer
/// also reads it turned, readings.h), the reference frames go through the networks in
/// batches, each frame in its readings where the fit has them, and the per-frame results are smoothed over time before
/// they are assembled. Smoothing acts on what varies smoothly in a motion: each joint's
/// rotation (sign-aligned quaternions, weighted mean, renormalised), its posed position (the
/// translation follows from it), and the residual over LBS — a Gaussian window over frames,
/// truncated at 3σ and renormalised at the sequence ends; so is the mend of torn skin
/// (tear_repair.h), each frame's mend being what it moves. Jitter is the mean norm of the
/// posed joints' second difference, |p(t+1) − 2p(t) + p(t−1)|, in millimetres per frame².

#include <string>
#include <vector>

#include "skinpose/infer/pose_transfer.h"

namespace skinpose {

struct SequenceOptions {
  /// How each frame is transferred; its reference name is each frame's own (the names given).
  PoseTransferOptions transfer;
  int batch = 8;                 ///< reference frames per network pass
  double smoothing_frames = 1.0; ///< σ of the temporal Gaussian, in frames; 0: none
  /// Smoothing keeps a fitted frame's joints joined (bones at their lengths): the frame's
  /// joints sit where their smoothed parents carry them, as a rig plays it. For an animated
  /// rig (skin_animation.h): BCN_Epileptic.X onto the bundled 13380-vertex body, plain
  /// skinning's RMS error 6.2 → 1.9 mm per metre of height, joint jitter 3 % higher
  /// (docs/animation.md). Off, joints are smoothed where they are, and jitter is the lowest.
  bool keep_joints_joined = false;
  bool show_progress = true;
};

struct SequenceResult {
  std::vector<Mesh> frames;  ///< the source in each reference frame's pose
  Rig source_rig;            ///< file frame
  /// [T] each frame's joint transforms, source → posed, in the source's file frame, after
  /// smoothing: with source_rig, what an animated rig plays (infer/skin_animation.h).
  std::vector<Transforms> transforms;
  double seconds = 0;        ///< networks and assembly, not file reading
  double raw_jitter_mm = 0;  ///< before smoothing
  double jitter_mm = 0;      ///< after
};

/// `references` and `names` (for errors) in frame order; at least one frame.
SequenceResult transfer_sequence(PoseNetworks& networks, const Mesh& source, const std::vector<Mesh>& references,
                                 const std::vector<std::string>& names, const SequenceOptions& options);

/// Joint jitter (mm per frame²) of posed joint positions [T][J,3] in meters.
double joint_jitter_mm(const std::vector<JointPositions>& joints);

}  // namespace skinpose
