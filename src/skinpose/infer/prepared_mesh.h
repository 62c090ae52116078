#pragma once
/// \file prepared_mesh.h
/// A user's mesh made ready for the networks, the first step of every rig and transfer: put
/// in its canonical frame (user_frame.h), welded, densified where it is low-poly, simplified
/// to the network's resolution, and, where its file's skeleton names a person, rigged by it
/// (skeleton_rig.h). The readings (readings.h, facing.h, lying.h) turn it whole.

#include <optional>
#include <string>

#include <Eigen/Core>

#include "skinpose/forward/network_config.h"
#include "skinpose/infer/network_mesh.h"
#include "skinpose/mesh/canonical_frame.h"
#include "skinpose/mesh/rig.h"
#include "skinpose/mesh/weld.h"

namespace skinpose {

/// A user's mesh ready for the networks.
struct PreparedMesh {
  CanonicalFrame frame;  ///< the file → the networks' frame, turned when the body faced away
  WeldedMesh welded;     ///< in that frame
  NetworkMesh network;
  bool turned = false;   ///< turned around (180° about the vertical) from the file's front
  /// Every rotation applied for the networks since the file's canonical frame: the turn
  /// round, a roll upright (lying.h). `frame` includes it.
  Eigen::Matrix3f rotation = Eigen::Matrix3f::Identity();
  /// The file's own skeleton as ours (skeleton_rig.h), at every welded vertex, in `frame`; the
  /// mesh is rigged by it instead of the rigging network.
  std::optional<Rig> skeleton_rig;
};

/// The file mesh in its canonical frame (FrameOptions), welded (seam copies of a vertex are
/// one surface point), midpoint-subdivided when it has under half the network resolution
/// (a low-poly figure; its own vertices come first) and simplified for the networks. With
/// `file_skeleton`, a skin that names a person's limbs becomes its skeleton_rig. `name` prefixes errors.
PreparedMesh prepare_mesh(const Mesh& file_mesh, const FrameOptions& options, const NetworkConfig& config, const std::string& name,
                          bool file_skeleton = false);

/// 180° about the networks' vertical (+Y): (x, y, z) → (−x, y, −z).
inline Eigen::Matrix3f turn_around_rotation() { return Eigen::Vector3f(-1, 1, -1).asDiagonal(); }

/// The mesh turned by `rotation` about its canonical frame's origin, frame included; the
/// network input is bounding-box centred again, as the networks were trained.
void rotate(PreparedMesh& mesh, const Eigen::Matrix3f& rotation);
/// The mesh turned by turn_around_rotation(), frame included.
void turn_around(PreparedMesh& mesh);

}  // namespace skinpose
