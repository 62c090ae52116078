#pragma once
/// \file mesh_io.h
/// Reading and writing meshes by file extension (case-insensitive).
///   read:  .obj .ply .off .gltf .glb, and every format the installed assimp reads (.fbx .dae .x .b3d .iqm .smd …)
///   write: .obj .ply (binary little-endian) .off .gltf .glb

#include <filesystem>
#include <string>

#include "skinpose/mesh/mesh.h"

namespace skinpose {

/// Reads and validates a mesh. Throws IoError (missing/unreadable file, unknown extension),
/// ParseError (malformed or truncated content) or InvalidInputError (empty mesh, NaN,
/// index out of range, too many vertices); every message starts with the file name.
Mesh read_mesh(const std::filesystem::path& path);

/// Whether read_mesh reads files with this lower-case extension (".obj", ".fbx", …).
bool is_readable_mesh_extension(const std::string& extension);

/// Writes atomically (temp file, then rename). Throws IoError for an unknown extension or
/// a failed write. Only glTF keeps a skin; only OBJ keeps texcoords.
void write_mesh(const std::filesystem::path& path, const Mesh& mesh);

}  // namespace skinpose
