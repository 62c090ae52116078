#pragma once
/// \file part_integrity.h
/// Whether a result keeps a character's separate parts whole (issue 12 §2: armour plates,
/// hair, a shield, the boxes of a box figure). The parts are the connected components of the
/// source welded as a transfer welds it (identical positions merged, so a triangle soup's
/// pieces that share corners are one part).
/// - A part is *torn* when the result has an edge of it more than 2× longer or shorter, by
///   more than `opening`, than both the source's and the truth's edge: a stretch neither the
///   character nor its own animation makes (a real animation stretches a skirt between the
///   legs, so the truth alone would call the unchanged source torn).
/// - A part has *come apart* when a contact it has in both the source and the truth (a vertex
///   within `contact` of another part's) has opened by more than `opening`: the part was
///   flung off, or its neighbour left it.
/// The source unchanged breaks nothing, by construction.

#include "skinpose/mesh/mesh.h"

namespace skinpose {

struct PartIntegrityOptions {
  double contact = 0.01;  ///< fraction of the height: vertices of two parts this close touch
  double opening = 0.02;  ///< fraction of the height a contact may open, or a torn edge change, by
};

struct PartIntegrity {
  int parts = 0;   ///< separate parts of the welded source
  int torn = 0;    ///< parts with a torn edge
  int apart = 0;   ///< parts with an opened contact
  int broken = 0;  ///< parts torn or apart (each counted once)
  int torn_edges = 0, edges = 0;  ///< of the source's unique edges
};

/// `source` (its positions, its triangles and, welded, its parts), `predicted` and `truth`
/// [V,3] in the source's vertex order; `height` in the same units.
PartIntegrity part_integrity(const Mesh& source, const Vertices& predicted, const Vertices& truth, double height,
                             const PartIntegrityOptions& options = {});

}  // namespace skinpose
