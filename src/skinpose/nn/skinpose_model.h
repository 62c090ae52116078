#pragma once
/// \file skinpose_model.h
/// The whole network (rigging + transfer) with its config, and the model file
/// (forward/model_file.h, written as format 3; formats 1 and 2, LibTorch archives, still
/// load). Loading checks the version, every parameter's shape and the fingerprint, so a
/// damaged file is an error rather than a silently different model.

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>
#include <torch/nn/module.h>
#include <torch/serialize/input-archive.h>

#include "skinpose/forward/model_file.h"
#include "skinpose/forward/network_config.h"
#include "skinpose/nn/rigging_net.h"
#include "skinpose/nn/transfer_net.h"

namespace skinpose {

/// Format 2: a LibTorch archive with the weights' fingerprint.
inline constexpr int kFingerprintedLibTorchFormatVersion = 2;
/// Format 1 is format 2 without the weights' fingerprint; it still loads, unchecked.
inline constexpr int kUnfingerprintedModelFormatVersion = 1;

/// Where a pose pass takes the rigs that the transfer net reads.
enum class RigSource {
  predicted,     ///< the rigging net's, with gradients (stages 1 and 3)
  frozen,        ///< the rigging net's, without gradients (stage 2)
  ground_truth,  ///< the input's own weights and joints (oracle runs); no rigging pass
};

struct PoseOptions {
  RigSource rigs = RigSource::predicted;
  bool transfer = true;  ///< run the transfer net (stage 1 needs only the rigs)
  /// Optional [2B,V,J], the sources' then the references': Sparse-Softmax keeps these
  /// weights' top K (the GT-index variant; RiggingNetImpl::forward's support_weights).
  torch::Tensor support;
};

struct PosePrediction {
  RigPrediction rigs;  ///< [2B,…]: the B sources', then the B references'; empty for ground_truth
  torch::Tensor posed; ///< [B,Vs,3] the source in the reference's pose; undefined without transfer
};

class SkinposeModelImpl : public torch::nn::Module {
 public:
  explicit SkinposeModelImpl(NetworkConfig config);

  /// The sequence training and validation share: rig both meshes in one batched pass (so
  /// sources and references must share a vertex count, as training pairs do; InvalidInputError
  /// otherwise), hand the rigs to the transfer net with the input's meshes, pose the source.
  /// `input`'s weights and joints are read only for RigSource::ground_truth.
  PosePrediction pose(const TransferInput& input, const PoseOptions& options = {});

  const NetworkConfig& config() const { return config_; }
  RiggingNet rigging{nullptr};
  TransferNet transfer{nullptr};

 private:
  NetworkConfig config_;
};
TORCH_MODULE(SkinposeModel);

/// The model's parameters as a model file's.
ModelFile model_file(SkinposeModel& model, const nlohmann::json& metadata = nlohmann::json::object());
/// A model with a file's parameters. Throws InvalidInputError naming `source` when one is
/// missing or has another shape.
SkinposeModel model_from_file(const ModelFile& file, const std::string& source);

/// Writes format 3, atomically. `metadata`: training data, steps, revision — anything JSON.
void save_model(const std::filesystem::path& path, SkinposeModel& model, const nlohmann::json& metadata = nlohmann::json::object());

/// Loads `weights` (a model file's or a checkpoint's) into `model`, checking that every
/// parameter and buffer keeps the shape the model's config gives it. Throws
/// InvalidInputError naming `file` and the first tensor that differs.
void load_weights(SkinposeModel& model, torch::serialize::InputArchive& weights, const std::string& file);

struct LoadedModel {
  SkinposeModel model{nullptr};
  nlohmann::json metadata;
};
/// Any format (1–3). Throws IoError (missing), ParseError (not a model file, truncated,
/// damaged weights) or InvalidInputError (another format version, mismatched parameters),
/// naming the file.
LoadedModel load_model(const std::filesystem::path& path);

}  // namespace skinpose
