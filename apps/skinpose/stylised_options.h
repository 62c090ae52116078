#pragma once
/// \file stylised_options.h
/// `--stylised`, `--stylised-scale` and `--stylised-thickness` for the commands that make
/// pairs (generate, train): bodies restyled to other proportions (body/proportions.h).

#include <CLI/CLI.hpp>

#include "skinpose/body/body_model.h"
#include "skinpose/data/pair_generator.h"

namespace skinpose::cli {

struct StylisedFlags {
  double probability = 0.0;
  float max_scale = 1.6f;
  float max_thickness = 1.0f;
  /// Sets them in `options`; throws InvalidInputError where restyling is asked of a body
  /// whose skeleton has no parts to scale.
  void apply(const BodyModel& body, PairGeneratorOptions& options) const;
};

void add_stylised_options(CLI::App* command, StylisedFlags& flags);

}  // namespace skinpose::cli
