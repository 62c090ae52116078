#pragma once
/// \file weld.h
/// Merging the duplicate vertices that exporters create at UV and normal seams, only when a
/// caller asks: readers never weld, so vertex order and count stay as in the file.

#include <cstdint>
#include <vector>

#include "skinpose/mesh/mesh.h"
#include "skinpose/mesh/rig.h"

namespace skinpose {

struct WeldedMesh {
  /// vertices: the first occurrence of each position cluster, in original order;
  /// triangles remapped; texcoords kept; a skin keeps each kept vertex's influences
  Mesh mesh;
  /// original_to_welded  [V_original] the welded vertex each original vertex became;
  /// original = welded vertices gathered by this map (the way back for output)
  std::vector<std::int32_t> original_to_welded;
};

/// Merges vertices closer than `tolerance` (mesh units; 0 merges only identical positions).
/// Triangles that collapse to a repeated index are kept (degenerate, counted by
/// count_degenerate_triangles), so face count and order are unchanged.
WeldedMesh weld_vertices(const Mesh& mesh, float tolerance = 0.0f);

/// Values per welded vertex [V_welded,3] → values per original vertex [V_original,3].
Vertices unweld(const Vertices& welded, const std::vector<std::int32_t>& original_to_welded);

/// A rig of the welded mesh → the same rig with one weight row per original vertex.
Rig unweld(const Rig& welded, const std::vector<std::int32_t>& original_to_welded);

}  // namespace skinpose
