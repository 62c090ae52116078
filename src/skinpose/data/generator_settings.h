#pragma once
/// \file generator_settings.h
/// The pair generator's settings that need the body to be checked or read for: restyled
/// proportions (body/proportions.h) and poses from motion capture (body/mocap_poses.h). The
/// commands that make pairs (generate, train) set them the same way.

#include <filesystem>

#include "skinpose/body/body_model.h"
#include "skinpose/data/pair_generator.h"

namespace skinpose {

struct StylisedSettings {
  double probability = 0.0;  ///< that a body is restyled
  float max_scale = 1.6f;    ///< each part scaled within [1/S, S]
  float max_thickness = 1.0f;  ///< limbs thickened within [1/√T, T] (1: not drawn)
};

/// Sets them in `options`; throws InvalidInputError where restyling is asked of a body whose
/// skeleton has no parts to scale.
void set_stylised(const BodyModel& body, const StylisedSettings& stylised, PairGeneratorOptions& options);

struct MocapSettings {
  double probability = 0.0;      ///< of a pose drawn from the clips
  std::filesystem::path folder;  ///< empty: default_mocap_directory()
};

/// Reads the clips (retargeted onto `body`'s default shape) into `options` when asked for:
/// the training clips, or the tuning clips where `options.held_out_library`. Prints how many;
/// throws IoError for a missing folder, InvalidInputError for a body that is not human.
void set_mocap_poses(const BodyModel& body, const MocapSettings& mocap, PairGeneratorOptions& options);

}  // namespace skinpose
