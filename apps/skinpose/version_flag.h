#pragma once
/// \file version_flag.h
/// `skinpose --version`: the project's version, and where this binary finds its shipped
/// files (the model and the page), so that an installed or unpacked copy can be checked.

#include <CLI/CLI.hpp>

namespace skinpose::cli {

/// Adds `--version` to `app`.
void add_version_flag(CLI::App& app);

}  // namespace skinpose::cli
