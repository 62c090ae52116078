#pragma once
/// \file gltf_document.h
/// What reading a glTF file's meshes and sampling its animations share: the parsed file,
/// typed accessor reads, the node tree and node transforms. Every error names the file.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <tiny_gltf.h>

#include "skinpose/mesh/mesh.h"

namespace skinpose {

struct GltfDocument {
  tinygltf::Model model;
  std::string source;          ///< the path, for errors
  std::vector<int> parent_of;  ///< [nodes] parent node, -1 for a root
  std::vector<int> roots;      ///< the default scene's nodes (all parentless nodes without scenes)

  /// Throws InvalidInputError naming the file.
  [[noreturn]] void fail(const std::string& message) const;

  /// Accessor `index` as doubles, [count · components], normalized integers mapped to
  /// [0,1] or [−1,1] as the spec says. Throws for a wrong component count, a sparse
  /// accessor or one that reads past its buffer (ParseError: a truncated file).
  std::vector<double> read_accessor(int index, int components) const;
};

/// Parses .gltf (embedded or external buffers) or .glb, images skipped undecoded; throws
/// ParseError naming the file when tinygltf cannot read it, InvalidInputError for a broken
/// node tree.
GltfDocument load_gltf_document(const std::filesystem::path& path);

/// The meshes of the default scene as read_gltf reads them (gltf_io.h), before validation,
/// with the node each vertex came from and the skin index (−1 without one).
struct GltfMeshes {
  Mesh mesh;
  std::vector<int> vertex_nodes;  ///< [V] the mesh node of each vertex
  int skin = -1;
};
GltfMeshes read_gltf_meshes(const GltfDocument& document);

/// A node's local transform as glTF states it: a matrix, or translation, rotation and scale
/// (the form animation channels drive; a node with a matrix is never animated).
struct GltfNodeTransform {
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
  std::optional<Eigen::Matrix4d> matrix;
  /// The matrix, or T · R · S.
  Eigen::Matrix4d local() const;
};
GltfNodeTransform gltf_node_transform(const tinygltf::Node& node);

/// Every node's local transform as the file states it, unanimated [nodes].
std::vector<GltfNodeTransform> gltf_rest_transforms(const GltfDocument& document);
/// The transforms' matrices [nodes].
std::vector<Eigen::Matrix4d> local_matrices(const std::vector<GltfNodeTransform>& transforms);
/// World transforms [nodes] of the default scene's tree for local transforms [nodes]
/// (identity for nodes outside the scene).
std::vector<Eigen::Matrix4d> gltf_world_transforms(const GltfDocument& document, const std::vector<Eigen::Matrix4d>& local);

/// The vertices [V,3] of `meshes` as a viewer shows them when the nodes are at `world`:
/// skinned vertices by the skin (joint world × inverse bind, weights renormalised), the
/// others rigidly with their node, which read_gltf_meshes placed at its rest world transform
/// (`rest_world_inverse` [nodes] undoes that). A skinned mesh's vertex without weight stays
/// in bind space.
Vertices pose_gltf_meshes(const GltfDocument& document, const GltfMeshes& meshes, const std::vector<Eigen::Matrix4d>& world,
                          const std::vector<Eigen::Matrix4d>& rest_world_inverse);

}  // namespace skinpose
