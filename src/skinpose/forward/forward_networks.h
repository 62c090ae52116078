#pragma once
/// \file forward_networks.h
/// The rigging and transfer networks' forward pass without LibTorch (Eigen), from a model
/// file: the same function as nn/rigging_net.h and nn/transfer_net.h in inference, equal to
/// them within float rounding (tests/forward/forward_networks_test.cpp). Inference needs no
/// LibTorch, so `skinpose rig` and `transfer` skip its second of start-up (docs/startup.md).

#include <filesystem>
#include <memory>
#include <string>

#include "skinpose/forward/edge_conv_layer.h"
#include "skinpose/forward/model_file.h"
#include "skinpose/forward/pose_networks.h"

namespace skinpose {

class ForwardNetworks : public PoseNetworks {
 public:
  /// Throws InvalidInputError naming `file` when a parameter is missing or has another
  /// shape than the config gives it.
  ForwardNetworks(const ModelFile& model, const std::string& file);

  const NetworkConfig& config() const override { return config_; }
  std::vector<NetworkRig> rig(const std::vector<const NetworkInput*>& meshes) override;
  std::vector<Vertices> transfer(const NetworkInput& source, const NetworkRig& source_rig, const std::vector<const NetworkInput*>& references,
                                 const std::vector<NetworkRig>& reference_rigs) override;

  /// One mesh's rig.
  NetworkRig rig_one(const NetworkInput& mesh) const;
  /// The source posed like one reference.
  Vertices transfer_one(const NetworkInput& source, const NetworkRig& source_rig, const NetworkInput& reference, const NetworkRig& reference_rig) const;

 private:
  NetworkConfig config_;
  // Rigging (nn/rigging_net.h).
  std::vector<GKEdgeConvLayer> weight_encoder_, joint_encoder_;
  DenseLayer shape_feature_, head1_, head2_, head3_, joint_offset_;
  std::vector<SkeletonEdgeConvLayer> joint_skeleton_;
  // Transfer (nn/transfer_net.h).
  std::vector<GKEdgeConvLayer> encoder_;
  std::vector<SkeletonEdgeConvLayer> skeleton_;
  DenseLayer decoder1_, decoder2_, decoder3_;
};

/// Reads a model file (model_file.h) into networks ready to run.
std::unique_ptr<ForwardNetworks> open_forward_networks(const std::filesystem::path& path);

}  // namespace skinpose
