#include "mocap_options.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "skinpose/body/mocap_poses.h"
#include "skinpose/body/skeleton.h"
#include "skinpose/util/error.h"

namespace skinpose::cli {

void MocapFlags::apply(const BodyModel& body, PairGeneratorOptions& options) const {
  options.mocap_probability = probability;
  if (probability <= 0.0) return;
  if (body.skeleton().family() != human_skeleton().family()) {
    throw InvalidInputError(fmt::format("--mocap-poses: {} is not a human body (the clips are of people)", body.description()));
  }
  const std::filesystem::path folder = directory.empty() ? default_mocap_directory() : std::filesystem::path(directory);
  const JointPositions rest = body.shaped(body.shape_from_json(nlohmann::json::object())).joints;
  MocapLibrary library = read_mocap_library(folder, rest);
  const bool tuning = options.held_out_library;
  options.mocap_poses = std::make_shared<const std::vector<Pose>>(std::move(tuning ? library.tuning : library.training));
  fmt::print(stderr, "mocap: {} poses from {} of {} clips in {} ({})\n", options.mocap_poses->size(),
             tuning ? library.tuning_clips.size() : library.clip_count - library.tuning_clips.size(), library.clip_count, folder.string(),
             tuning ? "the tuning clips" : "the training clips");
}

void add_mocap_options(CLI::App* command, MocapFlags& flags) {
  command->add_option("--mocap-poses", flags.probability,
                      "probability of a pose from motion capture (BVH clips on CC_Base's skeleton; the native protocol takes the held-out tuning clips)")
      ->check(CLI::Range(0.0, 1.0));
  command->add_option("--mocap", flags.directory, "the motion-capture folder (default: $SKINPOSE_MOCAP, else ../shared/data/mocap)");
}

}  // namespace skinpose::cli
