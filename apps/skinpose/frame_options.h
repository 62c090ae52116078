#pragma once
/// \file frame_options.h
/// `--up`, `--front`, `--meters-per-unit` for the commands that take a user's meshes, and
/// the `--reference-…` versions of `transfer` for a reference in another frame.

#include <string>

#include <CLI/CLI.hpp>

#include "skinpose/mesh/canonical_frame.h"

namespace skinpose::cli {

struct FrameFlags {
  std::string up;              ///< empty: y (or, for a reference, the source's)
  std::string front;           ///< empty: the default for `up` (or the source's)
  float meters_per_unit = 0;   ///< 0: from the surface area (or the source's setting)
  /// The frame options (throws InvalidInputError for a bad axis).
  FrameOptions options() const;
  /// The same, with empty flags taken from `fallback`'s.
  FrameOptions options(const FrameFlags& fallback) const;
};

/// Registers `--{prefix}up`, `--{prefix}front`, `--{prefix}meters-per-unit`.
void add_frame_options(CLI::App* command, FrameFlags& flags, const std::string& prefix = "", const std::string& whose = "the meshes'");

}  // namespace skinpose::cli
