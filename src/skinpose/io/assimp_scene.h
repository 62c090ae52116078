#pragma once
/// \file assimp_scene.h
/// What reading a mesh and playing an animation through assimp share: the file imported
/// (triangulated, animation keys past their animation's end moved to its end with a note,
/// validated) and its meshes placed by a pose of the node tree.

#include <filesystem>
#include <memory>
#include <string>
#include <unordered_map>

#include <Eigen/Core>
#include <assimp/Importer.hpp>
#include <assimp/scene.h>

#include "skinpose/mesh/mesh.h"

namespace skinpose {

struct AssimpScene {
  std::unique_ptr<Assimp::Importer> importer;  ///< owns `scene`
  const aiScene* scene = nullptr;
  std::string source;  ///< the file, for errors
};

/// Throws IoError when the file cannot be opened, ParseError when assimp cannot read it.
AssimpScene load_assimp_scene(const std::filesystem::path& path);

/// Local transforms of some nodes that replace their own (`mTransformation`): a frame of an
/// animation. Nodes not in it keep theirs.
using NodePose = std::unordered_map<const aiNode*, Eigen::Matrix4d>;

/// Every node's meshes, in node order, placed by the node tree under `pose`: a mesh by its
/// node's world transform, a skinned one by its bones' nodes (bone world × offset matrix).
/// With an empty pose this is the scene as stored; its bones become a Skin bound to it.
/// Posed (`with_skin` false), the skin is left out: its bind is the stored pose, not this one.
Mesh assimp_scene_mesh(const AssimpScene& scene, const NodePose& pose = {}, bool with_skin = true);

Eigen::Matrix4d to_eigen(const aiMatrix4x4& m);

}  // namespace skinpose
