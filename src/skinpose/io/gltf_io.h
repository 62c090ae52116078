#pragma once
/// \file gltf_io.h
/// glTF 2.0 (.gltf with embedded or external buffers, .glb) through tinygltf.
///
/// Reading: every mesh node of the default scene in node order, each primitive's vertices
/// appended in accessor order (glTF vertices are already split at UV seams; weld_vertices
/// merges them when a caller wants that), placed as a viewer shows the file: unskinned meshes
/// by their node's world transform, skinned ones by their skin (joint world × inverse bind;
/// glTF ignores a skinned node's own transform). The skin (one per file) keeps joint names,
/// parents and every JOINTS_n/WEIGHTS_n set; its inverse bind matrices are those of the pose
/// shown, so the vertices are its bind pose. `GltfMeshes::vertex_nodes` maps the vertices
/// back to their nodes (gltf_document.h).

#include <filesystem>

#include "skinpose/mesh/mesh.h"

namespace skinpose {

Mesh read_gltf(const std::filesystem::path& path);

/// Writes a .glb (binary) or .gltf (one embedded base64 buffer), by the extension. A skin
/// becomes one node per joint (named, parented, bind-pose local matrix), a glTF skin with
/// its inverse bind matrices, and JOINTS_n/WEIGHTS_n sets of four. Atomic.
void write_gltf(const std::filesystem::path& path, const Mesh& mesh);

}  // namespace skinpose
