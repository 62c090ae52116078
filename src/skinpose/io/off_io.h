#pragma once
/// \file off_io.h
/// Object File Format (ascii OFF, COFF, NOFF, CNOFF): extra per-vertex and per-face
/// columns (colors, normals) are ignored; polygons are fan-triangulated.

#include <filesystem>
#include <string_view>

#include "skinpose/mesh/mesh.h"

namespace skinpose {

Mesh parse_off(std::string_view text, const std::string& source);
Mesh read_off(const std::filesystem::path& path);

/// Atomic: temp file, then rename.
void write_off(const std::filesystem::path& path, const Mesh& mesh);

}  // namespace skinpose
