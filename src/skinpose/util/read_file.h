#pragma once
/// \file read_file.h
/// Whole-file reads with the error messages skinpose promises.

#include <filesystem>
#include <string>

namespace skinpose {

/// The file's bytes. Throws IoError naming the file when it does not exist, is a
/// directory, or cannot be read.
std::string read_file_bytes(const std::filesystem::path& path);

/// Throws the same IoError as read_file_bytes when `path` is missing, a directory, or
/// cannot be opened; reads nothing.
void require_readable_file(const std::filesystem::path& path);

}  // namespace skinpose
