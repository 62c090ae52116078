#pragma once
/// \file cli_run.h
/// Runs the real `skinpose` executable (SKINPOSE_CLI_PATH) in a scratch folder, as scripts
/// outside the project do, and checks its one-line errors.

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "skinpose/util/read_file.h"
#include "support/test_meshes.h"

namespace skinpose {

struct CliRun {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline CliRun run_cli(const test::ScratchDir& dir, const std::string& arguments) {
  const std::string command = fmt::format("'{}' {} > '{}' 2> '{}' < /dev/null", SKINPOSE_CLI_PATH, arguments,
                                          dir.path("stdout").string(), dir.path("stderr").string());
  const int status = std::system(command.c_str());
  CliRun run;
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.out = read_file_bytes(dir.path("stdout"));
  run.err = read_file_bytes(dir.path("stderr"));
  return run;
}

/// Non-zero exit and exactly one stderr line "skinpose: error: …" that contains `needle`.
inline void expect_one_line_error(const CliRun& run, const std::string& needle) {
  EXPECT_NE(run.exit_code, 0);
  EXPECT_EQ(run.err.rfind("skinpose: error: ", 0), 0u) << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  EXPECT_NE(run.err.find(needle), std::string::npos) << run.err;
  EXPECT_EQ(run.out, "");
}

}  // namespace skinpose
