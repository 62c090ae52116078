#pragma once
/// \file forward_command.h
/// `skinpose rig|transfer|eval|bench|train|serve …` runs `skinpose-networks` from beside
/// this binary with the same arguments (exec: same process, same exit code and signals).

#include <CLI/CLI.hpp>

namespace skinpose::cli {

/// Adds the network commands to `app` as hand-overs: their options and --help are the other
/// binary's. `argv` is main's, passed on unchanged.
void add_network_command_forwards(CLI::App& app, char** argv);

}  // namespace skinpose::cli
