#include "skinpose/data/generator_settings.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "skinpose/body/mocap_poses.h"
#include "skinpose/body/proportions.h"
#include "skinpose/rig/skeleton.h"
#include "skinpose/util/error.h"

namespace skinpose {

void set_stylised(const BodyModel& body, const StylisedSettings& stylised, PairGeneratorOptions& options) {
  if (stylised.probability > 0 && scaled_parts(body.skeleton()).empty()) {
    throw InvalidInputError(fmt::format("--stylised: {} has no parts to scale (body/proportions.h names the human's and the quadruped's)", body.description()));
  }
  options.stylised_probability = stylised.probability;
  options.stylised_max_scale = stylised.max_scale;
  options.stylised_max_thickness = stylised.max_thickness;
}

void set_mocap_poses(const BodyModel& body, const MocapSettings& mocap, PairGeneratorOptions& options) {
  options.mocap_probability = mocap.probability;
  if (mocap.probability <= 0.0) return;
  if (body.skeleton().family() != human_skeleton().family()) {
    throw InvalidInputError(fmt::format("--mocap-poses: {} is not a human body (the clips are of people)", body.description()));
  }
  const std::filesystem::path folder = mocap.folder.empty() ? default_mocap_directory() : mocap.folder;
  const JointPositions rest = body.shaped(body.shape_from_json(nlohmann::json::object())).joints;
  MocapLibrary library = read_mocap_library(folder, rest);
  const bool tuning = options.held_out_library;
  options.mocap_poses = std::make_shared<const std::vector<Pose>>(std::move(tuning ? library.tuning : library.training));
  fmt::print(stderr, "mocap: {} poses from {} of {} clips in {} ({})\n", options.mocap_poses->size(),
             tuning ? library.tuning_clips.size() : library.clip_count - library.tuning_clips.size(), library.clip_count, folder.string(),
             tuning ? "the tuning clips" : "the training clips");
}

}  // namespace skinpose
