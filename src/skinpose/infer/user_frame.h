#pragma once
/// \file user_frame.h
/// Between a user's file and the networks' frame (Y up, +Z front, meters, centred): meshes go
/// in, rigs and transforms come back out in the file's own axes, units and place.

#include "skinpose/rig/lbs.h"
#include "skinpose/mesh/canonical_frame.h"
#include "skinpose/mesh/rig.h"

namespace skinpose {

/// A copy of `mesh` with its vertices in `frame` (skin dropped: the networks make their own).
Mesh to_canonical(const CanonicalFrame& frame, const Mesh& mesh);

/// The rig's joints back in the file's frame (weights do not depend on the frame).
Rig from_canonical(const CanonicalFrame& frame, Rig rig);

/// Skinning transforms that act in the canonical frame, conjugated to act in the file's:
/// A' = F⁻¹ A F with F(v) = s R (v − c).
Transforms from_canonical(const CanonicalFrame& frame, const Transforms& transforms);

}  // namespace skinpose
