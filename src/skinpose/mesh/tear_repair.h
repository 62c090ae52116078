#pragma once
/// \file tear_repair.h
/// Mending a posed surface where skinning tore it. A rig whose weights jump between two bones
/// that turn apart (a hand read half as forearm, a thigh read as belly) stretches the edges
/// between them to several times their rest length: a tear a viewer sees at once, however
/// small the vertex error. Around every such edge a patch is re-solved as-rigid-as-possible
/// (Sorkine and Alexa 2007, uniform weights) from the surface around it, which keeps its pose:
/// the patch takes its rest shape, turned as its surroundings turn. The mend fades in between
/// `onset` and `ratio` (by the patch's worst edge), so that an animation whose edges stretch
/// past the onset frame by frame changes smoothly rather than snapping.

#include "skinpose/mesh/mesh.h"
#include "skinpose/mesh/topology.h"

namespace skinpose {

struct TearRepairOptions {
  // Chosen on the tuning pairs (docs/inference.md, "Mending tears"): wider patches or an
  // earlier onset pull well-posed skin along with the tear (native PMD 78.7 → 92 at two rings
  // from 1.5×).
  double ratio = 2.0;         ///< an edge is torn when posed more than this times longer or shorter than at rest
  double onset = 1.8;         ///< a patch is mended in part from this stretch, fully from `ratio`
  double min_change = 0.005;  ///< and its length changed by more than this (mesh units: a sliver does not count)
  int rings = 1;              ///< the patch: stretched edges' vertices and this many rings around them
  int iterations = 4;         ///< as-rigid-as-possible steps after the first solve
};

struct TearRepair {
  int torn_edges = 0;        ///< before the repair: past `ratio`
  int stretched_edges = 0;   ///< past `onset` (the torn ones among them)
  int patch_vertices = 0;    ///< vertices re-solved
  int rigid_parts = 0;       ///< separate parts the patch covered whole, turned rigidly instead
};

/// What the mend reads of the mesh that no pose changes: its edges, their rings and its
/// separate parts. Built once for a mesh posed many times (the frames of a sequence).
struct TearRepairTopology {
  Edges edges;
  VertexRings rings;
  Components parts;
};
TearRepairTopology tear_repair_topology(const Mesh& rest);

/// `posed` [V,3] (the vertices of `rest` after skinning) mended in place. A separate part the
/// patch covers whole has nothing around it to take a pose from (a box of a box figure): it
/// takes its rest shape under the rigid motion that best fits it.
TearRepair repair_tears(const Mesh& rest, const TearRepairTopology& topology, Vertices& posed, const TearRepairOptions& options = {});
TearRepair repair_tears(const Mesh& rest, Vertices& posed, const TearRepairOptions& options = {});

}  // namespace skinpose
