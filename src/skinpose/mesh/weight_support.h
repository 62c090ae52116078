#pragma once
/// \file weight_support.h
/// Skinning weights kept to where their joint is on the surface. The networks read points,
/// so where a body touches itself (hands together, a thigh against the belly, a crouch) a
/// vertex takes some weight of the part it touches: a left hand 0.2 of the right hand's
/// joint, a thigh some of the spine's. Under LBS such weight pulls skin along with a part
/// that is far away along the body, and the skin between them tears. Each joint's weight is
/// therefore kept only within a geodesic distance of the vertices it dominates: the
/// distance along the mesh's edges, which a touch does not shorten.

#include "skinpose/mesh/mesh.h"
#include "skinpose/mesh/subset_interpolation.h"

namespace skinpose {

/// weights [V,C] (non-negative rows) over the vertices of `mesh` → the same with
/// each joint's weight scaled by 1 up to `radius` (geodesic, in the vertices' units) from
/// the vertices where that joint is the heaviest, falling linearly to 0 at twice that, and
/// each row renormalised. A vertex keeps its heaviest joint, so no row is emptied. A joint
/// keeps its weights on the pieces of the mesh where it is nowhere the heaviest (no path
/// along the surface leads there from its own vertices); radius ≤ 0 returns the weights.
VertexValues restrict_to_surface_support(const VertexValues& weights, const Mesh& mesh, float radius);

}  // namespace skinpose
