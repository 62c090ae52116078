#include "skinpose/util/folder_listing.h"

#include <algorithm>
#include <system_error>

#include <fmt/format.h>

#include "skinpose/util/error.h"
#include "skinpose/util/file_extension.h"

namespace skinpose {

std::vector<std::filesystem::path> files_in_folder(const std::filesystem::path& folder, const std::function<bool(const std::string&)>& wanted) {
  std::error_code error;
  std::filesystem::directory_iterator entries(folder, error);
  if (error) throw IoError(fmt::format("{}: cannot list the folder: {}", folder.string(), error.message()));
  std::vector<std::filesystem::path> files;
  for (const auto& entry : entries) {
    if (entry.is_regular_file() && wanted(lowercase_extension(entry.path()))) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace skinpose
