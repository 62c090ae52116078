#include "stylised_options.h"

namespace skinpose::cli {

std::array<CLI::Option*, 3> add_stylised_options(CLI::App* command, StylisedSettings& settings) {
  return {command->add_option("--stylised", settings.probability,
                              "probability that a body is restyled: its parts scaled about their joints (stylised characters, other animals; body/proportions.h)")
              ->check(CLI::Range(0.0, 1.0)),
          command->add_option("--stylised-scale", settings.max_scale,
                              "restyled bodies: each part scaled within [1/S, S] (a human head within [1/√S, S²]; a quadruped's trunk within [1/√S, √S], its tail [1/S², S])")
              ->check(CLI::Range(1.0f, 4.0f)),
          command->add_option("--stylised-thickness", settings.max_thickness,
                              "restyled bodies: each limb (arms, legs; a quadruped's legs, neck and tail) also thickened across its bone within [1/√T, T], its length kept (1: not drawn)")
              ->check(CLI::Range(1.0f, 4.0f))};
}

}  // namespace skinpose::cli
