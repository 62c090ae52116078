#pragma once
/// \file assimp_io.h
/// FBX, Collada and other interchange formats through assimp. Meshes of every node are
/// appended in node order with node transforms applied; vertices come as assimp gives them
/// (split per corner by some importers: weld_vertices merges them on request). Bones become
/// a Skin: names, parents from the node tree, inverse bind matrices in world space.

#include <filesystem>
#include <string_view>

#include "skinpose/mesh/mesh.h"

namespace skinpose {

/// The extensions (lower case, with the dot) read through assimp.
bool is_assimp_extension(std::string_view extension);

Mesh read_with_assimp(const std::filesystem::path& path);

}  // namespace skinpose
