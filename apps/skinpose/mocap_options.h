#pragma once
/// \file mocap_options.h
/// `--mocap-poses` and `--mocap` for the commands that make pairs (generate, train): human
/// poses drawn from motion-capture clips (body/mocap_poses.h).

#include <CLI/CLI.hpp>

#include "skinpose/data/generator_settings.h"

namespace skinpose::cli {

/// `--mocap-poses` (returned: train's --recipe fills it when not given) and `--mocap`.
CLI::Option* add_mocap_options(CLI::App* command, MocapSettings& settings);

}  // namespace skinpose::cli
