#pragma once
/// \file forward_command.h
/// `skinpose eval|train|upgrade-model …` runs `skinpose-networks` from beside
/// this binary with the same arguments (exec: same process, same exit code and signals).

#include <CLI/CLI.hpp>

namespace skinpose::cli {

/// Adds the LibTorch commands to `app` as hand-overs: their options and --help are the other
/// binary's. `argv` is main's, passed on unchanged.
void add_libtorch_command_forwards(CLI::App& app, char** argv);

}  // namespace skinpose::cli
