#include "version_flag.h"

#include <filesystem>
#include <string>

#include <fmt/format.h>

#include "model_option.h"
#include "skinpose/util/install_layout.h"
#include "skinpose/version.h"

namespace skinpose::cli {

namespace {
std::string found_or_missing(const std::filesystem::path& path) {
  std::error_code error;
  return std::filesystem::exists(path, error) ? path.string() : path.string() + " (missing)";
}
}  // namespace

void add_version_flag(CLI::App& app) {
  app.set_version_flag("--version", [] {
    return fmt::format("skinpose {}\nmodel: {}\npage: {}", kVersion, found_or_missing(default_model_path()),
                       found_or_missing(shipped_page_folder(executable_folder()) / "index.html"));
  });
}

}  // namespace skinpose::cli
