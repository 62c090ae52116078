#pragma once
/// \file gltf_animation.h
/// A glTF file's animation played back as meshes: the node channels sampled (STEP, LINEAR
/// with quaternion slerp, CUBICSPLINE), then every vertex posed as a glTF viewer poses it —
/// skinned vertices by the file's own skin (linear blend skinning with its inverse bind
/// matrices), the rest rigidly with their node. Morph-target weights are not applied.

#include <filesystem>
#include <string>
#include <vector>

#include "skinpose/mesh/mesh.h"

namespace skinpose {

struct AnimationFrames {
  std::string name;           ///< the animation's name, or "animation N"
  std::vector<double> times;  ///< [T] seconds, from the first key on, 1/fps apart
  std::vector<Mesh> frames;   ///< [T] posed meshes, vertices and triangles as read_gltf gives them
};

/// Samples animation `animation` of a .glb/.gltf at `frames_per_second` from its first key
/// to its last (at most `max_frames`). Throws InvalidInputError naming the file when it has
/// no such animation, or ParseError when it cannot be read.
AnimationFrames sample_gltf_animation(const std::filesystem::path& path, double frames_per_second, int animation = 0, int max_frames = 100000);

}  // namespace skinpose
