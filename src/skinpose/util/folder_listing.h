#pragma once
/// \file folder_listing.h
/// The files of a folder that a command takes in bulk (reference frames, benchmark
/// characters), chosen by extension and in name order, so a run is the same on any file system.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace skinpose {

/// The regular files directly in `folder` whose lowercase_extension `wanted` accepts,
/// sorted by path. Throws IoError naming the folder when it cannot be listed.
std::vector<std::filesystem::path> files_in_folder(const std::filesystem::path& folder, const std::function<bool(const std::string&)>& wanted);

}  // namespace skinpose
