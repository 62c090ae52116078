#pragma once
/// \file file_extension.h

#include <filesystem>
#include <string>

namespace skinpose {

/// ".obj" for "Body.OBJ": the extension, lower case, with its dot ("" when there is none).
std::string lowercase_extension(const std::filesystem::path& path);

}  // namespace skinpose
