#pragma once
/// \file frame_options.h
/// `--up`, `--front`, `--meters-per-unit` for the commands that take a user's meshes.

#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "skinpose/mesh/canonical_frame.h"

namespace skinpose::cli {

struct FrameFlags {
  std::string up = "y";
  std::string front;            ///< empty: the default for `up`
  float meters_per_unit = 0;    ///< 0: from the surface area
  FrameOptions options() const;  ///< throws InvalidInputError for a bad axis
};

void add_frame_options(CLI::App* command, FrameFlags& flags);

}  // namespace skinpose::cli
