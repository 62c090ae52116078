#pragma once
/// \file network_config.h
/// Every hyper-parameter of the two networks, in one place: saved in the model file and
/// never hard-coded twice. The paper gives the structure; the widths, k and layer counts
/// are ours (docs/networks.md).

#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "skinpose/rig/skeleton.h"

namespace skinpose {

/// The seed paper's Table 2 ablations.
struct AblationSwitches {
  bool plain_softmax = false;    ///< N(S): softmax instead of Sparse-Softmax
  bool cross_entropy = false;    ///< N(K): cross-entropy instead of the top-k KL loss
  bool all_ones_weights = false; ///< N(W): an all-ones weight matrix in the transfer branch
};

struct NetworkConfig {
  /// The skeleton the networks rig and pose: the joint count, Skeleton EdgeConv's
  /// neighbourhoods, the joints of every rig they predict.
  Skeleton skeleton = human_skeleton();
  int network_vertices = 2000;  ///< the resolution meshes are resampled to
  int knn = 16;                 ///< neighbours of the dynamic kNN in feature space
  int sparse_top_k = 4;         ///< K of Sparse-Softmax (eqs. 5–6)
  std::vector<int> rig_widths = {64, 64, 128};       ///< the 3 GKEdgeConv of each rigging branch
  int rig_global_width = 256;   ///< width of the global (max-pooled) shape feature
  int rig_head_width = 128;     ///< hidden width of the per-vertex weight MLP
  std::vector<int> joint_skeleton_widths = {128, 128};  ///< Skeleton EdgeConv of joint regression
  std::vector<int> transfer_widths = {64, 64, 128};     ///< the shared transfer encoder
  std::vector<int> transfer_skeleton_widths = {256, 256};  ///< Skeleton EdgeConv → T [J, h_t]
  int decoder_width = 256;      ///< hidden width of the vertex decoder MLP (3 layers)
  /// What the decoder's displacement is added to: "source" (the source's own vertices, our
  /// displacement form of eq. 14) or "skeleton_lbs" (ours: the source posed by skeleton LBS,
  /// skeleton_prior.h; the decoder then also sees those positions).
  std::string transfer_prior = "source";
  AblationSwitches ablation;

  int joint_count() const { return skeleton.joint_count(); }
  int latent_transform_width() const { return transfer_skeleton_widths.back(); }

  /// The defaults above on `skeleton`.
  static NetworkConfig standard(const Skeleton& skeleton = human_skeleton());
};

nlohmann::json config_to_json(const NetworkConfig& config);
/// Throws InvalidInputError naming a missing or inconsistent field. A config written before
/// skeletons were data (joint_names and joint_parents, no "skeleton") is the human skeleton's.
NetworkConfig config_from_json(const nlohmann::json& json);

}  // namespace skinpose
