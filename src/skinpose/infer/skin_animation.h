#pragma once
/// \file skin_animation.h
/// A transferred motion as an animated rig, what animation tools play and edit: the source's
/// mesh bound to its rig at rest (world-aligned joint frames, as `skinpose rig` writes it) and
/// per frame each joint's rotation relative to its parent's, and the root's translation,
/// taken from the sequence's joint transforms (lbs.h's G_j = G_parent · [R_j | J_j − J_parent]).
/// Plain skinning of those keys is the per-frame result less what is not skinning: the
/// network's residual, the mend of torn skin, rigid parts, and joints that the transforms pull
/// apart. The playback error says how far that is; `exact` keys the difference as one morph
/// target per frame.

#include <vector>

#include "skinpose/io/gltf_io.h"
#include "skinpose/mesh/rig.h"

namespace skinpose {

struct AnimatedRig {
  Mesh mesh;                ///< the source's mesh, its skin the rig at rest
  SkinAnimation animation;  ///< extras: the playback error, in mm per metre of height
  /// Plain skinning against the per-frame result, over every vertex of every frame, in mm per
  /// metre of the source's height (the largest side of its bounding box): the largest and the
  /// root mean square. With `exact`, what the morph targets add back.
  double max_error_mm_per_m = 0, rms_error_mm_per_m = 0;
};

/// `source` [V] and `rig` [V] in the source's file frame; `transforms` [T] source → posed
/// (SequenceResult::transforms); `frames` [T] the per-frame results (the source's topology);
/// `times` [T] seconds, increasing.
AnimatedRig animated_rig(const Mesh& source, const Rig& rig, const std::vector<Transforms>& transforms, const std::vector<Mesh>& frames,
                         const std::vector<double>& times, bool exact);

/// Frame t of the animation played by plain skinning of `rig` at rest (no morph targets).
Vertices play_skin_animation(const Rig& rig, const Vertices& rest, const SkinAnimation& animation, std::size_t t);

}  // namespace skinpose
