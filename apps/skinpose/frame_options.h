#pragma once
/// \file frame_options.h
/// `--up`, `--front`, `--meters-per-unit` for the commands that take a user's meshes, and
/// the `--reference-…` versions of `transfer` for a reference in another frame.

#include <string>

#include <CLI/CLI.hpp>

#include "skinpose/mesh/canonical_frame.h"

namespace skinpose::cli {

struct FrameFlags {
  std::string up;              ///< empty: detected (orientation.h)
  std::string front;           ///< empty: detected with up, else the default for `up`
  float meters_per_unit = 0;   ///< 0: from the surface area (or the source's setting)
  bool detect_facing = false;  ///< the source's flag covers both meshes (infer/facing.h)
  /// The frame options (throws InvalidInputError for a bad axis).
  FrameOptions options() const;
  /// A reference's: its own flags, else the source's flags, else detected, where a reference
  /// that only its shape could orient takes the source's axes (`source_axes`).
  FrameOptions reference_options(const FrameFlags& source, const Orientation& source_axes) const;
};

/// Registers `--{prefix}up`, `--{prefix}front`, `--{prefix}meters-per-unit`.
void add_frame_options(CLI::App* command, FrameFlags& flags, const std::string& prefix = "", const std::string& whose = "the meshes'");

/// Prints how a user's mesh is read: its frame (describe_frame) and, where the networks are
/// not shown all of it, what they are not shown (describe_hidden_parts).
void print_reading(const Mesh& mesh, const FrameOptions& frame, const std::string& name);

/// Registers `--detect-facing` (infer/facing.h), for commands that run the networks.
void add_facing_option(CLI::App* command, FrameFlags& flags);

}  // namespace skinpose::cli
