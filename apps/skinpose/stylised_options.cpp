#include "stylised_options.h"

#include <fmt/format.h>

#include "skinpose/body/proportions.h"
#include "skinpose/util/error.h"

namespace skinpose::cli {

void StylisedFlags::apply(const BodyModel& body, PairGeneratorOptions& options) const {
  if (probability > 0 && scaled_parts(body.skeleton()).empty()) {
    throw InvalidInputError(fmt::format("--stylised: {} has no parts to scale (body/proportions.h names the human's and the quadruped's)", body.description()));
  }
  options.stylised_probability = probability;
  options.stylised_max_scale = max_scale;
  options.stylised_max_thickness = max_thickness;
}

void add_stylised_options(CLI::App* command, StylisedFlags& flags) {
  command->add_option("--stylised", flags.probability, "probability that a body is restyled: its parts scaled about their joints (stylised characters, other animals; body/proportions.h)")
      ->check(CLI::Range(0.0, 1.0));
  command->add_option("--stylised-scale", flags.max_scale, "restyled bodies: each part scaled within [1/S, S] (a human head within [1/√S, S²]; a quadruped's trunk within [1/√S, √S], its tail [1/S², S])")
      ->check(CLI::Range(1.0f, 4.0f));
  command->add_option("--stylised-thickness", flags.max_thickness,
                      "restyled bodies: each limb (arms, legs; a quadruped's legs, neck and tail) also thickened across its bone within [1/√T, T], its length kept (1: not drawn)")
      ->check(CLI::Range(1.0f, 4.0f));
}

}  // namespace skinpose::cli
