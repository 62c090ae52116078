#include "skinpose/eval/animated_character.h"

#include <fmt/format.h>

#include "skinpose/io/mesh_io.h"
#include "skinpose/mesh/canonical_frame.h"
#include "skinpose/mesh/geometry.h"
#include "skinpose/util/error.h"

namespace skinpose {

namespace {

/// Most frames sampled from one animation.
constexpr int kMaxFrames = 600;

}  // namespace

AnimatedCharacter load_animated_character(const std::filesystem::path& path, double frames_per_second, BodyPlan plan) {
  AnimatedCharacter character;
  character.name = path.filename().string();
  character.rest = read_mesh(path);
  FrameOptions detect = with_body_plan({}, plan);
  detect.detect_axes = true;
  const Orientation orientation = resolve_orientation(character.rest, detect);
  character.frame.up = orientation.up;
  character.frame.front = orientation.front;
  character.frame.meters_per_unit =
      meters_per_unit_from_size(surface_area(character.rest), bounding_box(character.rest.vertices).extent().maxCoeff(), detect.body_sizes);
  const Vertices canonical = to_canonical(canonical_frame(character.rest, character.frame, path.string()), character.rest.vertices);
  character.height = (canonical.col(1).maxCoeff() - canonical.col(1).minCoeff()) / character.frame.meters_per_unit;
  character.animation = sample_animation(path, frames_per_second, 0, kMaxFrames);
  if (character.animation.frames.size() < 2) throw InvalidInputError(fmt::format("{}: its animation has a single frame", path.string()));
  return character;
}

}  // namespace skinpose
