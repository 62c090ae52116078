#include "skinpose/util/install_layout.h"

#include <cstdlib>
#include <system_error>

namespace skinpose {

std::filesystem::path executable_folder() {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? std::filesystem::path() : self.parent_path();
}

std::filesystem::path installed_share_folder(const std::filesystem::path& code_folder) {
  if (code_folder.empty()) return {};
  std::filesystem::path folder = code_folder;
  for (int level = 0; level < 4; ++level) {
    const std::filesystem::path share = folder / ".." / "share" / "skinpose";
    std::error_code error;
    if (std::filesystem::is_directory(share, error)) return std::filesystem::weakly_canonical(share, error);
    if (!folder.has_parent_path() || folder.parent_path() == folder) break;
    folder = folder.parent_path();
  }
  return {};
}

std::string shipped_model_path(const std::filesystem::path& code_folder, const std::string& build_tree_model) {
  if (const char* path = std::getenv("SKINPOSE_MODEL"); path != nullptr && *path != '\0') return path;
  const std::filesystem::path share = installed_share_folder(code_folder);
  if (!share.empty()) {
    const std::filesystem::path installed = share / "models" / "skinpose.pt";
    std::error_code error;
    if (std::filesystem::is_regular_file(installed, error)) return installed.string();
  }
  return build_tree_model;
}

std::filesystem::path shipped_page_folder(const std::filesystem::path& code_folder) {
  const std::filesystem::path beside = code_folder / "web";
  std::error_code error;
  if (std::filesystem::is_regular_file(beside / "index.html", error)) return beside;
  const std::filesystem::path share = installed_share_folder(code_folder);
  if (!share.empty() && std::filesystem::is_regular_file(share / "web" / "index.html", error)) return share / "web";
  return beside;
}

}  // namespace skinpose
