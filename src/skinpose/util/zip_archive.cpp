#include "skinpose/util/zip_archive.h"

#include <zip.h>

#include <algorithm>
#include <memory>

#include <fmt/format.h>

#include "skinpose/util/error.h"
#include "skinpose/util/read_file.h"

namespace skinpose {

std::map<std::string, std::string> read_zip_entries(const std::filesystem::path& path) {
  const std::string source = path.string();
  require_readable_file(path);
  int error_code = 0;
  std::unique_ptr<zip_t, decltype(&zip_close)> archive(zip_open(source.c_str(), ZIP_RDONLY, &error_code), &zip_close);
  if (!archive) throw NotAZipArchiveError(fmt::format("{}: not a zip archive", source));
  std::map<std::string, std::string> entries;
  const std::uint64_t file_bytes = std::filesystem::file_size(path);
  const zip_int64_t count = zip_get_num_entries(archive.get(), 0);
  for (zip_int64_t e = 0; e < count; ++e) {
    zip_stat_t stat;
    zip_stat_init(&stat);
    if (zip_stat_index(archive.get(), static_cast<zip_uint64_t>(e), 0, &stat) != 0 || (stat.valid & ZIP_STAT_SIZE) == 0 || stat.name == nullptr) {
      throw ParseError(fmt::format("{}: unreadable zip entry {}", source, e));
    }
    const std::string name = stat.name;
    // A stored entry is as large as its bytes in the file, and deflate expands at most ~1032:1:
    // a size claimed beyond that is damage, refused before it is allocated.
    const bool stored = (stat.valid & ZIP_STAT_COMP_METHOD) != 0 && stat.comp_method == ZIP_CM_STORE;
    const bool sized = (stat.valid & ZIP_STAT_COMP_SIZE) != 0;
    const std::uint64_t most = !sized ? kMaxZipEntryBytes : stored ? stat.comp_size : std::min<std::uint64_t>(kMaxZipEntryBytes, stat.comp_size * 1032 + 1024);
    if (stat.size > kMaxZipEntryBytes || stat.size > most || (sized && stat.comp_size > file_bytes)) {
      throw ParseError(fmt::format("{}: entry {} claims {} bytes from {} in the file", source, name, stat.size, sized ? stat.comp_size : 0));
    }
    std::unique_ptr<zip_file_t, decltype(&zip_fclose)> file(zip_fopen_index(archive.get(), static_cast<zip_uint64_t>(e), 0), &zip_fclose);
    if (!file) throw ParseError(fmt::format("{}: cannot open entry {}", source, name));
    std::string bytes(static_cast<std::size_t>(stat.size), '\0');
    if (zip_fread(file.get(), bytes.data(), stat.size) != static_cast<zip_int64_t>(stat.size)) {
      const bool crc = zip_error_code_zip(zip_file_get_error(file.get())) == ZIP_ER_CRC;
      throw ParseError(fmt::format("{}: {} entry {}", source, crc ? "damaged (CRC mismatch):" : "truncated", name));
    }
    entries[name] = std::move(bytes);
  }
  return entries;
}

void write_zip_entries(const std::filesystem::path& path, const std::vector<std::pair<std::string, std::string>>& entries) {
  // libzip writes to a path of its own choosing; build beside the target, then move it in.
  std::filesystem::path temporary = path;
  temporary += ".building.tmp";
  std::filesystem::remove(temporary);
  int error_code = 0;
  zip_t* archive = zip_open(temporary.string().c_str(), ZIP_CREATE | ZIP_TRUNCATE, &error_code);
  if (archive == nullptr) throw IoError(fmt::format("{}: cannot create", path.string()));
  for (const auto& [name, bytes] : entries) {
    zip_source_t* source = zip_source_buffer(archive, bytes.data(), bytes.size(), 0);
    const zip_int64_t index = source == nullptr ? -1 : zip_file_add(archive, name.c_str(), source, ZIP_FL_OVERWRITE);
    if (index < 0 || zip_set_file_compression(archive, static_cast<zip_uint64_t>(index), ZIP_CM_STORE, 0) != 0) {
      if (source != nullptr && index < 0) zip_source_free(source);
      zip_discard(archive);
      throw IoError(fmt::format("{}: cannot add {}", path.string(), name));
    }
  }
  if (zip_close(archive) != 0) {
    zip_discard(archive);
    std::filesystem::remove(temporary);
    throw IoError(fmt::format("{}: write failed", path.string()));
  }
  std::filesystem::rename(temporary, path);
}

}  // namespace skinpose
