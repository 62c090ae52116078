#pragma once
/// \file assimp_animation.h
/// An animation of a file assimp reads (FBX, Collada, X, B3D, IQM, SMD, MD5, …) played back as
/// meshes: each node channel sampled (positions and scales linearly, rotations by slerp,
/// held at the first and last key), then every vertex posed as assimp_scene.h places it.
/// Times are the file's ticks over its ticks per second (25 when the file gives none).
/// Mesh (morph) animations are not applied.

#include <filesystem>

#include "skinpose/io/animation.h"

namespace skinpose {

AnimationFrames sample_assimp_animation(const std::filesystem::path& path, double frames_per_second, int animation = 0, int max_frames = 100000);

}  // namespace skinpose
