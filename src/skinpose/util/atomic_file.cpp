#include "skinpose/util/atomic_file.h"

#include <fstream>
#include <random>

#include <fmt/format.h>

#include "skinpose/util/error.h"

namespace skinpose {

namespace {

std::filesystem::path temporary_sibling(const std::filesystem::path& path) {
  // A random suffix keeps concurrent writers of the same destination apart.
  std::random_device entropy;
  const unsigned suffix = entropy();
  std::filesystem::path temporary = path;
  temporary += fmt::format(".{:08x}.tmp", suffix);
  return temporary;
}

}  // namespace

void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& write) {
  const std::filesystem::path temporary = temporary_sibling(path);
  try {
    {
      std::ofstream stream(temporary, std::ios::binary | std::ios::trunc);
      if (!stream) {
        throw IoError(fmt::format("{}: cannot open for writing", path.string()));
      }
      write(stream);
      stream.flush();
      if (!stream) throw IoError(fmt::format("{}: write failed", path.string()));
    }
    std::error_code rename_error;
    std::filesystem::rename(temporary, path, rename_error);
    if (rename_error) {
      throw IoError(fmt::format("{}: cannot move the finished file into place ({})",
                                path.string(), rename_error.message()));
    }
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw;
  }
}

}  // namespace skinpose
