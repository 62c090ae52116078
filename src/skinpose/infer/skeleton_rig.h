#pragma once
/// \file skeleton_rig.h
/// A file whose skeleton names a person's limbs is rigged by that skeleton, not by the rigging
/// network: its artist's skin is the truth about its parts, and the network's guess is what
/// confuses left with right and front with back (docs/inference.md, "A file's own
/// skeleton"). rig/human_bones.h reads the skeleton as our 24 joints; here that rig follows
/// the mesh into the networks' frame (canonical axes and units, welded, densified, the
/// network's subset), as a predicted rig would. A skeleton rig is the same whichever way the
/// mesh is turned, so such a mesh is read only as it is (readings.h).

#include <optional>

#include "skinpose/forward/pose_networks.h"
#include "skinpose/mesh/canonical_frame.h"
#include "skinpose/mesh/rig.h"
#include "skinpose/mesh/weld.h"

namespace skinpose {

struct PreparedMesh;

/// The file's own rig at every vertex of `welded` (`file_mesh` put in `frame` and welded),
/// joints in that frame; nullopt where the mesh has no skin or its skin names no person.
std::optional<Rig> welded_skeleton_rig(const Mesh& file_mesh, const CanonicalFrame& frame, const WeldedMesh& welded);

/// `rig` carried to the vertices that densifying added after its own (facing.h's
/// seen_densified appends them): each takes the weights of its nearest original vertex.
void extend_to_added_vertices(Rig& rig, const Vertices& vertices);

/// The mesh's skeleton rig as the networks take it: dense weights at the network's vertices,
/// joints in the network frame. `mesh.skeleton_rig` must be set.
NetworkRig network_skeleton_rig(const PreparedMesh& mesh, int joint_count);

}  // namespace skinpose
