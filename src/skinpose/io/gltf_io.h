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
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "skinpose/mesh/mesh.h"

namespace skinpose {

Mesh read_gltf(const std::filesystem::path& path);

/// Writes a .glb (binary) or .gltf (one embedded base64 buffer), by the extension. A skin
/// becomes one node per joint (named, parented, bind-pose local matrix), a glTF skin with
/// its inverse bind matrices, and JOINTS_n/WEIGHTS_n sets of four. Atomic.
void write_gltf(const std::filesystem::path& path, const Mesh& mesh);

/// A skeletal animation of a skinned mesh, as glTF keys it: per frame, each joint node's
/// rotation relative to its parent node, and each root joint's translation; the other
/// joints keep their bind offsets, so that an animator edits rotations only.
struct SkinAnimation {
  std::string name = "animation";
  std::vector<double> times;                                    ///< [T] seconds, increasing
  std::vector<std::vector<Eigen::Quaternionf>> rotations;       ///< [T][J] local rotations
  std::vector<std::vector<Eigen::Vector3f>> root_translations;  ///< [T][roots, in joint order] local translations
  /// [T] or empty: frame t's morph target, bind-space offsets [V,3] that the file weights 1
  /// at frame t and 0 elsewhere (what plain skinning leaves out of the exact result).
  std::vector<Vertices> morph_offsets;
  nlohmann::json extras = nlohmann::json::object();  ///< the animation's glTF extras
};

/// Writes `mesh` (which must have a skin) as write_gltf does, with one animation: LINEAR
/// rotation and translation keys on the joint nodes, and, with morph offsets, one morph
/// target per frame and STEP weight keys on every mesh node. InvalidInputError naming the
/// file where the animation does not fit the skin. Atomic.
void write_animated_gltf(const std::filesystem::path& path, const Mesh& mesh, const SkinAnimation& animation);

}  // namespace skinpose
