#pragma once
/// \file torch_networks.h
/// A LibTorch model behind inference's interface (forward/pose_networks.h): batches run as
/// one forward on the model's device. What evaluates a model file of format 1 or 2, and
/// what the forward pass without LibTorch is tested against.

#include <filesystem>
#include <memory>

#include "skinpose/forward/pose_networks.h"
#include "skinpose/nn/skinpose_model.h"

namespace skinpose {

class TorchNetworks : public PoseNetworks {
 public:
  /// Runs `model` in eval mode, on the device its parameters are on.
  explicit TorchNetworks(SkinposeModel model);

  const NetworkConfig& config() const override { return model_->config(); }
  std::vector<NetworkRig> rig(const std::vector<const NetworkInput*>& meshes) override;
  std::vector<Vertices> transfer(const NetworkInput& source, const NetworkRig& source_rig, const std::vector<const NetworkInput*>& references,
                                 const std::vector<NetworkRig>& reference_rigs) override;

 private:
  SkinposeModel model_;
};

/// A model file of any format: format 3 without LibTorch (forward/forward_networks.h, as
/// `skinpose transfer` runs it), formats 1 and 2 as TorchNetworks.
std::unique_ptr<PoseNetworks> open_networks(const std::filesystem::path& path);

}  // namespace skinpose
