#pragma once
/// \file gltf_animation.h
/// A glTF file's animation played back as meshes: the node channels sampled (STEP, LINEAR
/// with quaternion slerp, CUBICSPLINE), then every vertex posed as a glTF viewer poses it —
/// skinned vertices by the file's own skin (linear blend skinning with its inverse bind
/// matrices), the rest rigidly with their node. Morph-target weights are not applied.

#include <filesystem>

#include "skinpose/io/animation.h"

namespace skinpose {

/// Samples animation `animation` of a .glb/.gltf at `frames_per_second` from its first key
/// to its last (at most `max_frames`). Throws InvalidInputError naming the file when it has
/// no such animation, or ParseError when it cannot be read.
AnimationFrames sample_gltf_animation(const std::filesystem::path& path, double frames_per_second, int animation = 0, int max_frames = 100000);

}  // namespace skinpose
