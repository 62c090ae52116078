#pragma once
/// \file obj_io.h
/// Wavefront OBJ: `v` (extra color columns ignored), `vt`, `f` with v, v/vt, v//vn and
/// v/vt/vn corners, negative (relative) indices, polygons fan-triangulated. Normals,
/// groups, materials and lines are not kept: normals are recomputed after deformation.

#include <filesystem>
#include <string_view>

#include "skinpose/mesh/mesh.h"

namespace skinpose {

/// Parses OBJ text; `source` names it in errors (ParseError "source:line: …").
Mesh parse_obj(std::string_view text, const std::string& source);
Mesh read_obj(const std::filesystem::path& path);

/// Writes v (shortest round-trip decimal, so float values come back bit-exact), vt when the
/// mesh has texcoords, and one f per triangle. Atomic: temp file, then rename.
void write_obj(const std::filesystem::path& path, const Mesh& mesh);

}  // namespace skinpose
