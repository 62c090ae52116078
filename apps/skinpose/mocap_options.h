#pragma once
/// \file mocap_options.h
/// `--mocap-poses` and `--mocap` for the commands that make pairs (generate, train): human
/// poses drawn from motion-capture clips (body/mocap_poses.h).

#include <string>

#include <CLI/CLI.hpp>

#include "skinpose/body/body_model.h"
#include "skinpose/data/pair_generator.h"

namespace skinpose::cli {

struct MocapFlags {
  double probability = 0.0;
  std::string directory;  ///< empty: default_mocap_directory()
  /// Reads the clips (retargeted onto `body`'s default shape) into `options` when asked for:
  /// the training clips, or the tuning clips where `options.held_out_library`. Prints how
  /// many; throws IoError for a missing folder, InvalidInputError for a body that is not human.
  void apply(const BodyModel& body, PairGeneratorOptions& options) const;
};

void add_mocap_options(CLI::App* command, MocapFlags& flags);

}  // namespace skinpose::cli
