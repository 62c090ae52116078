#pragma once
/// \file skinpose_model.h
/// The whole network (rigging + transfer) with its config, and the model file: a LibTorch
/// archive holding a format version, the config and free-form metadata as JSON, and the
/// weights. Loading checks the version and every parameter's shape.

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>
#include <torch/nn/module.h>

#include "skinpose/nn/network_config.h"
#include "skinpose/nn/rigging_net.h"
#include "skinpose/nn/transfer_net.h"

namespace skinpose {

/// Bumped whenever the file layout or the meaning of a parameter changes.
inline constexpr int kModelFormatVersion = 1;

class SkinposeModelImpl : public torch::nn::Module {
 public:
  explicit SkinposeModelImpl(NetworkConfig config);

  const NetworkConfig& config() const { return config_; }
  RiggingNet rigging{nullptr};
  TransferNet transfer{nullptr};

 private:
  NetworkConfig config_;
};
TORCH_MODULE(SkinposeModel);

/// Writes atomically. `metadata`: training data, steps, revision — anything JSON.
void save_model(const std::filesystem::path& path, SkinposeModel& model, const nlohmann::json& metadata = nlohmann::json::object());

struct LoadedModel {
  SkinposeModel model{nullptr};
  nlohmann::json metadata;
};
/// Throws IoError (missing), ParseError (not a model file, truncated) or
/// InvalidInputError (another format version, mismatched parameters), naming the file.
LoadedModel load_model(const std::filesystem::path& path);

}  // namespace skinpose
