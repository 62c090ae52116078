#pragma once
/// \file gltf_io.h
/// glTF 2.0 (.gltf with embedded or external buffers, .glb) through tinygltf.
///
/// Reading: every mesh node of the default scene in node order, each primitive's vertices
/// appended in accessor order (glTF vertices are already split at UV seams; weld_vertices
/// merges them when a caller wants that). Node transforms are applied, except on skinned
/// nodes, whose vertices are in bind space by the glTF spec. The skin (one per file) keeps
/// joint names, parents, inverse bind matrices and every JOINTS_n/WEIGHTS_n set.

#include <filesystem>

#include "skinpose/mesh/mesh.h"

namespace skinpose {

Mesh read_gltf(const std::filesystem::path& path);

/// Writes a .glb (binary) or .gltf (one embedded base64 buffer), by the extension. A skin
/// becomes one node per joint (named, parented, bind-pose local matrix), a glTF skin with
/// its inverse bind matrices, and JOINTS_n/WEIGHTS_n sets of four. Atomic.
void write_gltf(const std::filesystem::path& path, const Mesh& mesh);

}  // namespace skinpose
