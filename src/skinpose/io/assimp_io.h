#pragma once
/// \file assimp_io.h
/// FBX, Collada, X, B3D, IQM, SMD, MD5 and every other format the installed assimp reads.
/// Meshes of every node are appended in node order, placed as a viewer shows them: by their
/// node's world transform, or when skinned by their bones' nodes (bone world × offset).
/// Vertices come as assimp gives them (split per corner by some importers: weld_vertices
/// merges them on request). Bones become a Skin: names, parents from the node tree, inverse
/// bind matrices of the pose shown, in world space. Assimp runs in a child process under
/// memory and time limits (assimp_scene.h), so a crash inside it is a one-line ParseError.

#include <filesystem>
#include <set>
#include <string>
#include <string_view>

#include "skinpose/mesh/mesh.h"

namespace skinpose {

/// The extensions (lower case, with the dot) the installed assimp reads, but for the ones
/// skinpose reads itself (.obj .ply .off .gltf .glb).
const std::set<std::string>& assimp_extensions();
bool is_assimp_extension(std::string_view extension);

Mesh read_with_assimp(const std::filesystem::path& path);

}  // namespace skinpose
