#pragma once
/// \file subdivide.h
/// Midpoint (4-to-1) subdivision: every edge gets a vertex at its middle and every triangle
/// becomes four. The original vertices keep their indices; new vertex V + e sits on unique
/// edge e. Used to make very fine versions of test meshes (the resolution sweep): positions,
/// per-vertex values and rigs of meshes sharing the topology subdivide the same way.

#include "skinpose/mesh/mesh.h"
#include "skinpose/mesh/rig.h"
#include "skinpose/mesh/topology.h"

namespace skinpose {

struct Subdivision {
  Mesh mesh;    ///< texcoords and skin are dropped
  Edges edges;  ///< [E,2] the edge each new vertex V + e splits
};

Subdivision subdivide_midpoints(const Mesh& mesh);

/// Positions of another mesh with the same topology, subdivided like `subdivision`.
Vertices subdivided_vertices(const Vertices& vertices, const Subdivision& subdivision);

/// A rig of the original vertices → the subdivided mesh's: a new vertex blends its edge's
/// two weight rows equally, keeping the largest `rig.vertex_weights.cols()` (renormalised).
Rig subdivided_rig(const Rig& rig, const Subdivision& subdivision);

}  // namespace skinpose
