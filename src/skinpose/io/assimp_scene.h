#pragma once
/// \file assimp_scene.h
/// What reading a mesh and playing an animation through assimp share: the file imported
/// (triangulated, animation keys past their animation's end moved to its end with a note,
/// validated) and its meshes placed by a pose of the node tree. Assimp itself runs in a
/// child process (read_assimp_isolated): it has known crashes and runaway allocations on
/// malformed files, and they must not take the caller down.

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>
#include <assimp/Importer.hpp>
#include <assimp/scene.h>

#include "skinpose/mesh/mesh.h"
#include "skinpose/util/byte_stream.h"

namespace skinpose {

struct AssimpScene {
  std::unique_ptr<Assimp::Importer> importer;  ///< owns `scene`
  const aiScene* scene = nullptr;
  std::string source;  ///< the file, for errors
  std::vector<std::string> notes;  ///< what was mended on the way, for notice()
};

/// Throws IoError when the file cannot be opened, ParseError when assimp cannot read it.
/// In this process: read_assimp_isolated is the way in.
AssimpScene load_assimp_scene(const std::filesystem::path& path);

/// Loads the file's scene in a child process under reader_limits() (util/isolated_call.h)
/// and runs `convert` on it there, which writes what it makes of the scene. Back in this
/// process the scene's notes are passed on (notice.h) and `receive` reads those bytes. A
/// crash, a hang or an allocation past the limit inside assimp is a one-line ParseError
/// naming the file.
void read_assimp_isolated(const std::filesystem::path& path, const std::function<void(const AssimpScene&, ByteWriter&)>& convert,
                          const std::function<void(ByteReader&)>& receive);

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
