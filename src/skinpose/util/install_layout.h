#pragma once
/// \file install_layout.h
/// Where the shipped files (models, the page, the bundled examples, the Blender add-on) are,
/// wherever skinpose runs from. An installed skinpose keeps them in `PREFIX/share/skinpose`,
/// found from the folder of the code that asks (`PREFIX/bin` for the binaries,
/// `PREFIX/lib/python3.X/dist-packages` for the Python module), so that a prefix can be moved
/// or unpacked anywhere. The build tree has no `share/`: there the callers fall back to the
/// source tree's files, as before installing.

#include <filesystem>
#include <string>

namespace skinpose {

/// The folder of the running executable (`/proc/self/exe`); empty where it cannot be read.
std::filesystem::path executable_folder();

/// The nearest `share/skinpose` beside `code_folder` or one of its three parents; empty
/// where there is none (the build tree).
std::filesystem::path installed_share_folder(const std::filesystem::path& code_folder);

/// The shipped model: `$SKINPOSE_MODEL` where set, else `models/skinpose.pt` of the installed
/// share above `code_folder`, else `build_tree_model` (the source tree's, compiled in).
std::string shipped_model_path(const std::filesystem::path& code_folder, const std::string& build_tree_model);

/// The page `skinpose serve` shows: `web/` beside `code_folder` (the build puts it beside the
/// binary), else the installed share's `web/`; returns the first of them, found or not, so
/// that a missing page can be named.
std::filesystem::path shipped_page_folder(const std::filesystem::path& code_folder);

}  // namespace skinpose
