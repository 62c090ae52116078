#pragma once
/// \file test_meshes.h
/// Small procedural meshes with hand-countable topology, and a scratch folder, for tests.

#include <filesystem>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>
#include <vector>

#include "skinpose/mesh/mesh.h"
#include "skinpose/mesh/rig.h"

namespace skinpose::test {

/// Icosahedron (subdivisions 0: V=12, E=30, F=20) refined by 4-to-1 splits projected to the
/// unit sphere: V = 10·4^s + 2, E = 30·4^s, F = 20·4^s.
Mesh icosphere(int subdivisions);

/// Unit square split into nx × ny quads, each cut by the diagonal (i,j)–(i+1,j+1):
/// V = (nx+1)(ny+1), F = 2·nx·ny, E = nx(ny+1) + ny(nx+1) + nx·ny. Lies in z = 0.
Mesh grid(int nx, int ny);

/// Axis-aligned unit cube [0,1]³, 8 vertices and 12 outward triangles; with `open_top`
/// the two triangles of the y = 1 face are left out (a hole with 4 boundary edges).
Mesh cube(bool open_top = false);

/// The cube with every face's corners duplicated (24 vertices), as exporters that split
/// at normal seams write it.
Mesh seam_split_cube();

/// Two disjoint tetrahedra (8 vertices, 8 triangles, 2 components).
Mesh two_tetrahedra();

/// The meshes one after another as the objects of one mesh (Mesh::objects), each named, as
/// a scene of several meshes is read; skins are dropped.
Mesh merged_objects(const std::vector<std::pair<std::string, Mesh>>& objects);

/// `parts` appended into one mesh (one part after another), each scaled about the origin
/// and then moved.
Mesh joined(const std::vector<std::tuple<Mesh, float, Eigen::RowVector3f>>& parts);

/// A chain of `joint_count` joints named "joint_0", "joint_1", … (each the parent of the
/// next), identity inverse bind matrices, every vertex weighted 1 to joint 0.
Skin chain_skin(int vertex_count, int joint_count);

/// The 24-joint skeleton standing in an A-pose (meters, +Y up, facing +Z, pelvis at 1 m):
/// joint positions [24,3] in the SMPL order of skeleton.h.
JointPositions standing_skeleton();

/// A body of ellipsoids, one around each bone of standing_skeleton and one for the head,
/// so +Y up, facing +Z, toes forward; 24 components of 162 vertices each, meters.
Mesh ellipsoid_body();

/// The same with a skin: each ellipsoid weighted 1 to its bone's parent joint (the head's to
/// the head), joints named as skeleton.h names them, bound where standing_skeleton puts them.
Mesh skinned_ellipsoid_body();

/// A fresh folder under the system temp directory, removed with its content on destruction.
class ScratchDir {
 public:
  ScratchDir();
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  std::filesystem::path path(std::string_view name) const { return root_ / std::string(name); }
  /// Writes `content` to `name` inside the folder (making its folders) and returns its path.
  std::filesystem::path write(std::string_view name, std::string_view content) const;

 private:
  std::filesystem::path root_;
};

}  // namespace skinpose::test
