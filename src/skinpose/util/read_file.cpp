#include "skinpose/util/read_file.h"

#include <fstream>
#include <iterator>

#include <fmt/format.h>

#include "skinpose/util/error.h"

namespace skinpose {

void require_readable_file(const std::filesystem::path& path) {
  std::error_code error;
  const auto status = std::filesystem::status(path, error);
  if (!std::filesystem::exists(status)) {
    throw IoError(fmt::format("{}: no such file", path.string()));
  }
  if (std::filesystem::is_directory(status)) {
    throw IoError(fmt::format("{}: is a directory, expected a file", path.string()));
  }
  std::ifstream stream(path, std::ios::binary);
  if (!stream) throw IoError(fmt::format("{}: cannot open for reading", path.string()));
}

std::string read_file_bytes(const std::filesystem::path& path) {
  require_readable_file(path);
  std::ifstream stream(path, std::ios::binary);
  if (!stream) throw IoError(fmt::format("{}: cannot open for reading", path.string()));
  std::string bytes((std::istreambuf_iterator<char>(stream)), std::istreambuf_iterator<char>());
  if (stream.bad()) throw IoError(fmt::format("{}: read failed", path.string()));
  return bytes;
}

}  // namespace skinpose
