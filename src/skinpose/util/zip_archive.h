#pragma once
/// \file zip_archive.h
/// Whole zip archives as named byte strings (libzip): the container of .npz arrays and of
/// model files. Every entry's declared size is checked before anything is allocated.

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "skinpose/util/error.h"

namespace skinpose {

/// The file is not a zip archive at all (another format, or cut short: the index is at the end).
class NotAZipArchiveError : public ParseError {
 public:
  using ParseError::ParseError;
};

/// Entries larger than this are refused before they are read (a zip header can claim anything).
inline constexpr std::uint64_t kMaxZipEntryBytes = std::uint64_t{1} << 31;

/// Every entry by name. IoError for a missing file, NotAZipArchiveError for something that
/// is not a zip, ParseError for a damaged (CRC) or an oversized entry; all name the file.
std::map<std::string, std::string> read_zip_entries(const std::filesystem::path& path);

/// Writes the entries, in order and uncompressed, atomically (IoError on failure).
void write_zip_entries(const std::filesystem::path& path, const std::vector<std::pair<std::string, std::string>>& entries);

}  // namespace skinpose
