#pragma once
/// \file ply_io.h
/// Stanford PLY, ascii and binary in both byte orders. Reads any element/property layout
/// (x, y, z of `vertex`; the `vertex_indices` list of `face`; everything else skipped);
/// polygons are fan-triangulated.

#include <filesystem>
#include <string_view>

#include "skinpose/mesh/mesh.h"

namespace skinpose {

enum class PlyFormat { ascii, binary_little_endian, binary_big_endian };

/// Parses PLY bytes; `source` names them in errors.
Mesh parse_ply(std::string_view bytes, const std::string& source);
Mesh read_ply(const std::filesystem::path& path);

/// Writes float x,y,z vertices and int32 triangle lists. Atomic: temp file, then rename.
void write_ply(const std::filesystem::path& path, const Mesh& mesh,
               PlyFormat format = PlyFormat::binary_little_endian);

}  // namespace skinpose
