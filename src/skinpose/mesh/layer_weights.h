#pragma once
/// \file layer_weights.h
/// Separate parts that lie on a bigger part of the same mesh (clothes, hair, armour plates,
/// eyes in their sockets) move with the surface beneath them (issue 12 §2): each of their
/// vertices takes the skinning weights of the nearest vertex of the bigger parts. A part
/// lies on others when at least half its vertices are that close to them; a part that
/// reaches away (a box figure's arm against its trunk, a head on its neck) keeps its own.

#include "skinpose/mesh/mesh.h"

namespace skinpose {

struct LayeredParts {
  int parts = 0;     ///< components that took the weights beneath them
  int vertices = 0;  ///< their vertices
};

/// The components of `mesh`, largest surface area first; each that lies on the larger ones
/// (half its vertices within `distance` of their vertices) has its vertices' rows of
/// `joints` / `weights` [V,K] replaced by those of their nearest vertex there, after those
/// took theirs, so a belt on a shirt on a body follows the body.
LayeredParts give_layers_the_weights_beneath(const Mesh& mesh, float distance, JointIndices& joints, JointWeights& weights);

}  // namespace skinpose
