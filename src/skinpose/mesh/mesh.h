#pragma once
/// \file mesh.h
/// The triangle mesh every stage of skinpose passes along. Vertex order and count are
/// exactly those of the file it came from: every metric compares meshes vertex by vertex.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace skinpose {

/// Row-major so that a block of vertices is contiguous xyz triples (zero-copy to tensors).
using Vertices = Eigen::Matrix<float, Eigen::Dynamic, 3, Eigen::RowMajor>;
using Triangles = Eigen::Matrix<std::int32_t, Eigen::Dynamic, 3, Eigen::RowMajor>;
using TexCoords = Eigen::Matrix<float, Eigen::Dynamic, 2, Eigen::RowMajor>;
using JointIndices = Eigen::Matrix<std::int32_t, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using JointWeights = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
/// [J,3] joint positions of a rig.
using JointPositions = Eigen::Matrix<float, Eigen::Dynamic, 3, Eigen::RowMajor>;
/// [J] one rigid transform per joint (column vectors), rest → posed: what LBS blends.
using Transforms = std::vector<Eigen::Matrix4f>;
/// [V,C] values per vertex (dense skinning weights, residuals, features).
using VertexValues = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// A skeleton bound to a mesh, as glTF and FBX store it.
struct Skin {
  /// joint_names  [J] unique names
  std::vector<std::string> joint_names;
  /// joint_parents  [J] index of the parent joint, -1 for a root
  std::vector<int> joint_parents;
  /// inverse_bind_matrices  [J] world → joint-local at bind time (column vectors)
  std::vector<Eigen::Matrix4f> inverse_bind_matrices;
  /// vertex_joints  [V,K] joint index of each of a vertex's K influence slots
  JointIndices vertex_joints;
  /// vertex_weights  [V,K] weight of each slot; unused slots have weight 0
  JointWeights vertex_weights;

  int joint_count() const { return static_cast<int>(joint_names.size()); }
};

/// One object of the scene a mesh was merged from (a glTF mesh node, an assimp node's
/// meshes, an OBJ `o`): a contiguous range of the mesh's vertices and one of its triangles,
/// in file order, whose triangles use only its own vertices. Writers that keep objects
/// (glTF, OBJ) write each as its own, so a posed result opens as the parts it came from.
struct MeshObject {
  std::string name;
  int first_vertex = 0, vertex_count = 0;
  int first_triangle = 0, triangle_count = 0;
};

struct Mesh {
  /// vertices  [V,3] float32, in the file's units and axes until put in a canonical frame
  Vertices vertices;
  /// triangles  [F,3] int32 vertex indices, counter-clockwise; polygons fan-triangulated
  Triangles triangles;
  /// texcoords  [T,2] float32 UV table (OBJ `vt`), empty when the file has none
  TexCoords texcoords;
  /// triangle_texcoords  [F,3] int32 indices into texcoords, -1 where a corner has none;
  /// empty when the mesh has no texcoords
  Triangles triangle_texcoords;
  /// the bound skeleton, when the file has one
  std::optional<Skin> skin;
  /// the file's format fixes its axes at +Y up, +Z front (glTF does); orientation.h trusts it
  bool format_y_up_z_front = false;
  /// the scene's objects, tiling vertices and triangles in order; empty: the mesh is one
  /// object. A reader keeps them only for two or more.
  std::vector<MeshObject> objects;

  int vertex_count() const { return static_cast<int>(vertices.rows()); }
  int triangle_count() const { return static_cast<int>(triangles.rows()); }
};

}  // namespace skinpose
