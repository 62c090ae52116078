#pragma once
/// \file rig_prediction.h
/// The rigging network on a user's mesh: its skeleton's joints and sparse skinning weights at
/// every one of the mesh's own vertices, in the mesh's own coordinates. The network runs at its
/// resolution; weights reach the other vertices by SubsetInterpolator (geodesic nearest,
/// then harmonic smoothing), are cut back to the network's top-k and renormalised.

#include "skinpose/forward/pose_networks.h"
#include "skinpose/infer/network_mesh.h"
#include "skinpose/mesh/canonical_frame.h"
#include "skinpose/mesh/rig.h"
#include "skinpose/mesh/subset_interpolation.h"

namespace skinpose {

/// The rigging network's output for one prepared mesh, in the network frame.
NetworkRig run_rigging_net(PoseNetworks& networks, const NetworkMesh& mesh);

/// Dense weights [V,J] → a Rig's k largest per vertex, renormalised (rows of zeros, which
/// interpolation never makes, fall back to the root joint).
void set_sparse_weights(Rig& rig, const VertexValues& dense, int k);

/// The radius, over the square root of the surface's area (a size its pose does not change),
/// within which a joint's weight is kept around the vertices it dominates
/// (mesh/weight_support.h): about 3 cm on an adult. Chosen on native tuning pairs
/// (docs/inference.md, "Weights kept to their part").
inline constexpr float kWeightSupportRadius = 0.025f;

/// The rig whose weights skin the mesh: each joint's weight kept to its support on the
/// network mesh (kWeightSupportRadius), then diffused over it (mesh/weight_diffusion.h,
/// λ = `lambda`; 0: not diffused). Rows keep summing to 1; the top-k cut comes later.
NetworkRig skinning_rig(const NetworkRig& rig, const NetworkMesh& mesh, float lambda);

/// The rig at the network's resolution (the kept vertices), in the user's frame.
Rig network_resolution_rig(const NetworkConfig& config, const NetworkMesh& mesh, const NetworkRig& rig);

/// Separate parts lie on the body beneath them when half their vertices are within this share
/// of the mesh's largest extent of it (mesh/layer_weights.h).
inline constexpr float kLayerDistance = 0.025f;

/// The rig at every vertex of `mesh`, the mesh `prepared` and `interpolator` were made from,
/// in its frame; separate parts lying on the body take the weights beneath them.
Rig full_resolution_rig(const NetworkConfig& config, const Mesh& mesh, const NetworkMesh& prepared, const NetworkRig& rig,
                        const SubsetInterpolator& interpolator);

/// All of it for one mesh: into the networks' frame (user_frame.h), prepare, run, carry
/// back, and the joints back into the file's frame. `name` prefixes errors.
/// The weights are those that skin (skinning_rig: kept to their support, diffused by
/// `weight_diffusion`) before they are carried back.
Rig predict_rig(PoseNetworks& networks, const Mesh& mesh, const std::string& name, const FrameOptions& frame = {}, float weight_diffusion = 0.0f);

}  // namespace skinpose
