#pragma once
/// \file cli_main.h
/// What both binaries' main() share: the global --threads option, and parsing with every
/// error reported as one line and a non-zero exit.

#include <CLI/CLI.hpp>

namespace skinpose::cli {

/// Adds `--threads N` to `app`; `apply(N)` runs once the command line is parsed.
void add_threads_option(CLI::App& app, void (*apply)(int));

/// Parses and runs the chosen command. Returns the exit code: 0; 1 for an error of the
/// work (one line on stderr); 2 for a bad command line.
int run_cli(CLI::App& app, int argc, char** argv);

}  // namespace skinpose::cli
