#pragma once
/// \file mesh_info.h
/// The summary `skinpose info` prints: what a user needs to know about a mesh before
/// rigging or transferring it.

#include <string>
#include <vector>

#include "skinpose/mesh/canonical_frame.h"
#include "skinpose/mesh/geometry.h"
#include "skinpose/mesh/mesh.h"

namespace skinpose {

struct MeshInfo {
  std::string file;
  int vertices = 0;
  int triangles = 0;
  long long edges = 0;
  BoundingBox bounds;
  double surface_area = 0.0;
  int components = 0;  ///< pieces connected through triangles (isolated vertices not counted)
  int isolated_vertices = 0;
  long long boundary_edges = 0;
  long long non_manifold_edges = 0;
  long long degenerate_triangles = 0;
  long long euler_characteristic = 0;
  bool closed = false;  ///< has triangles and no boundary edge
  int skin_joints = 0;  ///< 0 when the file has no skin
  std::vector<std::string> objects;  ///< the names of the scene's objects (Mesh::objects); empty: one
  Orientation orientation;     ///< the axes `rig` and `transfer` would use, and what told them
  float meters_per_unit = 0;   ///< the units they would use; 0 when nothing tells (no size)
};

/// Measures a validated mesh; `file` is only recorded. `frame` gives the axes and units
/// (default: detected).
MeshInfo describe_mesh(const Mesh& mesh, const std::string& file, const FrameOptions& frame = {.detect_axes = true});

/// One JSON object, keys as the MeshInfo fields (bounds as {"min":[..],"max":[..]}).
std::string mesh_info_json(const MeshInfo& info);
/// A few aligned lines for people.
std::string mesh_info_text(const MeshInfo& info);

}  // namespace skinpose
