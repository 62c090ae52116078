#pragma once
/// \file lying_body_gltf.h
/// A skinned character stored the way DCC exporters write Z-up ones: its vertices and bind
/// lying as Z-up data, the scene turning it upright by a root node's rotation. What a viewer
/// shows is the upright body; the stored positions are not.

#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <Eigen/LU>
#include <tiny_gltf.h>

#include "skinpose/io/gltf_document.h"
#include "skinpose/io/gltf_io.h"
#include "skinpose/mesh/canonical_frame.h"
#include "support/test_meshes.h"

namespace skinpose::test {

/// test::skinned_ellipsoid_body as Z-up data (up +z, front −y) in DIR/lying.gltf, whose scene
/// puts it under `root_rotation` (x, y, z, w).
inline std::filesystem::path lying_body_gltf(const ScratchDir& dir, const std::vector<double>& root_rotation) {
  Mesh body = skinned_ellipsoid_body();
  const Eigen::Matrix3f to_z_up = rotation_to_canonical(Axis::positive_z, Axis::negative_y).transpose();
  body.vertices = body.vertices * to_z_up.transpose();
  for (Eigen::Matrix4f& inverse_bind : body.skin->inverse_bind_matrices) {
    Eigen::Matrix4f bind = inverse_bind.inverse();
    bind.block<3, 1>(0, 3) = to_z_up * bind.block<3, 1>(0, 3);
    inverse_bind = bind.inverse();
  }
  const std::filesystem::path ours = dir.path("ours.glb");
  write_gltf(ours, body);
  tinygltf::Model model = load_gltf_document(ours).model;
  tinygltf::Node root;
  root.name = "Armature";
  root.rotation = root_rotation;
  root.children = model.scenes[0].nodes;
  model.nodes.push_back(root);
  model.scenes[0].nodes = {static_cast<int>(model.nodes.size()) - 1};
  std::ostringstream json;
  if (!tinygltf::TinyGLTF().WriteGltfSceneToStream(&model, json, /*prettyPrint=*/true, /*writeBinary=*/false)) {
    throw std::runtime_error("lying_body_gltf: tinygltf could not write the scene");
  }
  return dir.write("lying.gltf", json.str());
}

}  // namespace skinpose::test
