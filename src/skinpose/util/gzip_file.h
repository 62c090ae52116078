#pragma once
/// \file gzip_file.h

#include <filesystem>
#include <string>

namespace skinpose {

/// The decompressed content of a gzip file (a plain file is returned as it is). Throws
/// IoError for a missing or unreadable file, ParseError for corrupt compressed data.
std::string read_gzip_file(const std::filesystem::path& path);

}  // namespace skinpose
