#pragma once
/// \file animation.h
/// A file's animation played back as meshes, whatever its format: glTF through
/// gltf_animation.h, FBX, Collada, X, B3D, … through assimp_animation.h.

#include <filesystem>
#include <string>
#include <vector>

#include "skinpose/mesh/mesh.h"

namespace skinpose {

struct AnimationFrames {
  std::string name;           ///< the animation's name, or "animation N"
  std::vector<double> times;  ///< [T] seconds, from the first key on, 1/fps apart
  /// [T] posed meshes, vertices and triangles as read_mesh gives them, and the file's skin
  /// bound to each frame's pose (as read_mesh binds it to the pose a file shows)
  std::vector<Mesh> frames;
};

/// Whether the file's format can hold an animation skinpose plays (glTF, or one assimp reads).
bool is_animation_extension(const std::string& extension);

/// Samples animation `animation` of the file at `frames_per_second` from its first key to its
/// last (at most `max_frames`). Throws InvalidInputError naming the file when it has no such
/// animation or its format holds none, ParseError when it cannot be read.
AnimationFrames sample_animation(const std::filesystem::path& path, double frames_per_second, int animation = 0, int max_frames = 100000);

}  // namespace skinpose
