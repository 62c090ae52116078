#pragma once
/// \file animated_character.h
/// A character file as the real-character benchmarks read it (real_characters.h,
/// cross_characters.h): its rest mesh with its skin, its first animation played back, and
/// the one frame every transfer of it uses, whatever pose a frame is in.

#include <filesystem>
#include <string>

#include "skinpose/infer/body_plan.h"
#include "skinpose/infer/user_frame.h"
#include "skinpose/io/animation.h"
#include "skinpose/mesh/mesh.h"

namespace skinpose {

/// The axes its file gives (skeleton names, or its shape at rest) and the units of its rest
/// pose, for source and reference alike, as a user would pass `--up/--front/--meters-per-unit`
/// for a posed frame that lost its skeleton.
struct AnimatedCharacter {
  std::string name;  ///< the file's name
  Mesh rest;         ///< as read_mesh gives it, with the file's skin where it has one
  FrameOptions frame;
  double height = 0;  ///< file units, the rest pose's extent along its up axis
  AnimationFrames animation;
};

/// `plan`: the body plan the models rig (a horse's area is not a person's, nor its front).
/// Throws InvalidInputError naming the file when its animation has fewer than two frames.
AnimatedCharacter load_animated_character(const std::filesystem::path& path, double frames_per_second, BodyPlan plan);

}  // namespace skinpose
