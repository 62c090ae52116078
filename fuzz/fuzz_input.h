#pragma once
/// \file fuzz_input.h
/// What every fuzz target shares: the readers take paths, so each input is written to a
/// file of the right extension (in /dev/shm when it exists), then read. A skinpose::Error is
/// a correct rejection; anything else that escapes (another exception, a crash, a sanitizer
/// report, a leak, a time-out) is a finding.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "skinpose/util/error.h"
#include "skinpose/util/printable_text.h"

namespace skinpose::fuzz {

/// A folder of this process's own for input files.
inline std::filesystem::path scratch_folder() {
  static const std::filesystem::path folder = [] {
    const std::filesystem::path base = std::filesystem::exists("/dev/shm") ? "/dev/shm" : std::filesystem::temp_directory_path();
    const std::filesystem::path made = base / ("skinpose-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(made);
    return made;
  }();
  return folder;
}

/// `data` as the file `name` in the scratch folder.
inline std::filesystem::path write_input(const std::uint8_t* data, std::size_t size, const std::string& name) {
  const std::filesystem::path path = scratch_folder() / name;
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

/// Writes the input as `name` and runs `read` on it; skinpose's own errors are rejections,
/// and their messages must be one printable line (an error that quotes the file's bytes
/// escapes them), else it is a finding.
inline int read_input(const std::uint8_t* data, std::size_t size, const std::string& name, const std::function<void(const std::filesystem::path&)>& read) {
  const std::filesystem::path path = write_input(data, size, name);
  try {
    read(path);
  } catch (const Error& error) {
    if (!is_printable_line(error.what())) {
      std::fprintf(stderr, "error message is not one printable line: %s\n", printable_line(error.what()).c_str());
      std::abort();
    }
  }
  return 0;
}

}  // namespace skinpose::fuzz
