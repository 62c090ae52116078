#pragma once
/// \file skinpose_model.h
/// The whole network (rigging + transfer) with its config, and the model file: a LibTorch
/// archive holding a format version, the config and free-form metadata as JSON, the weights
/// and their fingerprint. Loading checks the version, every parameter's shape and the
/// fingerprint, so a damaged file is an error rather than a silently different model.

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>
#include <torch/nn/module.h>
#include <torch/serialize/input-archive.h>

#include "skinpose/nn/network_config.h"
#include "skinpose/nn/rigging_net.h"
#include "skinpose/nn/transfer_net.h"

namespace skinpose {

/// Bumped whenever the file layout or the meaning of a parameter changes.
inline constexpr int kModelFormatVersion = 2;
/// Version 1 is version 2 without the weights' fingerprint; it still loads, unchecked.
inline constexpr int kUnfingerprintedModelFormatVersion = 1;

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

/// Loads `weights` (a model file's or a checkpoint's) into `model`, checking that every
/// parameter and buffer keeps the shape the model's config gives it. Throws
/// InvalidInputError naming `file` and the first tensor that differs.
void load_weights(SkinposeModel& model, torch::serialize::InputArchive& weights, const std::string& file);

struct LoadedModel {
  SkinposeModel model{nullptr};
  nlohmann::json metadata;
};
/// Throws IoError (missing), ParseError (not a model file, truncated, damaged weights) or
/// InvalidInputError (another format version, mismatched parameters), naming the file.
LoadedModel load_model(const std::filesystem::path& path);

}  // namespace skinpose
