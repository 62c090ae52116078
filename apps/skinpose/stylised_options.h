#pragma once
/// \file stylised_options.h
/// `--stylised`, `--stylised-scale` and `--stylised-thickness` for the commands that make
/// pairs (generate, train): bodies restyled to other proportions (body/proportions.h).

#include <array>

#include <CLI/CLI.hpp>

#include "skinpose/data/generator_settings.h"

namespace skinpose::cli {

/// The three options, in that order (train's --recipe fills those not given).
std::array<CLI::Option*, 3> add_stylised_options(CLI::App* command, StylisedSettings& settings);

}  // namespace skinpose::cli
