#include "skinpose/nn/skinpose_model.h"

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <torch/serialize/input-archive.h>
#include <torch/utils.h>

#include "skinpose/nn/mesh_topology.h"
#include "skinpose/nn/tensor_fingerprint.h"
#include "skinpose/util/error.h"
#include "skinpose/util/read_file.h"

namespace skinpose {

namespace {

std::string tensor_text(const torch::Tensor& tensor) {
  const torch::Tensor bytes = tensor.to(torch::kUInt8).contiguous();
  return {reinterpret_cast<const char*>(bytes.data_ptr<uint8_t>()), static_cast<std::size_t>(bytes.numel())};
}

std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

}  // namespace

SkinposeModelImpl::SkinposeModelImpl(NetworkConfig config) : config_(std::move(config)) {
  rigging = register_module("rigging", RiggingNet(config_));
  transfer = register_module("transfer", TransferNet(config_));
}

PosePrediction SkinposeModelImpl::pose(const TransferInput& input, const PoseOptions& options) {
  PosePrediction out;
  TransferInput posed_input = input;
  if (options.rigs != RigSource::ground_truth) {
    if (input.source_vertices.size(1) != input.reference_vertices.size(1)) {
      throw InvalidInputError(fmt::format("pose: a batch's sources and references must have one vertex count, got {} and {}",
                                          input.source_vertices.size(1), input.reference_vertices.size(1)));
    }
    std::optional<torch::NoGradGuard> frozen;
    if (options.rigs == RigSource::frozen) frozen.emplace();
    const auto both = [](const torch::Tensor& s, const torch::Tensor& r) { return s.defined() ? torch::cat({s, r}) : torch::Tensor(); };
    out.rigs = rigging->forward(both(input.source_vertices, input.reference_vertices), concat_rings(input.source_rings, input.reference_rings),
                                both(input.source_knn, input.reference_knn), options.support);
    const int64_t b = input.source_vertices.size(0);
    posed_input.source_weights = out.rigs.weights.narrow(0, 0, b);
    posed_input.reference_weights = out.rigs.weights.narrow(0, b, b);
    posed_input.source_joints = out.rigs.joints.narrow(0, 0, b);
    posed_input.reference_joints = out.rigs.joints.narrow(0, b, b);
  }
  if (options.transfer) out.posed = transfer->forward(posed_input);
  return out;
}

void load_weights(SkinposeModel& model, torch::serialize::InputArchive& weights, const std::string& file) {
  // LibTorch's load replaces each tensor with the file's, whatever its shape: compare after.
  std::vector<std::pair<std::string, std::vector<int64_t>>> expected;
  for (const auto& item : model->named_parameters()) expected.emplace_back(item.key(), item.value().sizes().vec());
  for (const auto& item : model->named_buffers()) expected.emplace_back(item.key(), item.value().sizes().vec());
  model->load(weights);
  std::size_t index = 0;
  const auto check = [&](const std::string& name, const torch::Tensor& tensor) {
    const auto& [expected_name, expected_shape] = expected[index++];
    if (tensor.sizes().vec() != expected_shape) {
      throw InvalidInputError(fmt::format("{}: weights do not match the config ({} is {} in the file, {} in the config)", file, name,
                                          fmt::join(tensor.sizes().vec(), "x"), fmt::join(expected_shape, "x")));
    }
  };
  for (const auto& item : model->named_parameters()) check(item.key(), item.value());
  for (const auto& item : model->named_buffers()) check(item.key(), item.value());
}

ModelFile model_file(SkinposeModel& model, const nlohmann::json& metadata) {
  ModelFile file;
  file.config = model->config();
  file.metadata = metadata;
  // Buffers (the skeleton's neighbour lists) follow from the config: only parameters are stored.
  for (const auto& item : model->named_parameters()) {
    const torch::Tensor values = item.value().detach().to(torch::kCPU, torch::kFloat32).contiguous();
    WeightArray array;
    array.shape = values.sizes().vec();
    array.values.assign(values.data_ptr<float>(), values.data_ptr<float>() + values.numel());
    file.parameters.emplace_back(item.key(), std::move(array));
  }
  return file;
}

void save_model(const std::filesystem::path& path, SkinposeModel& model, const nlohmann::json& metadata) {
  write_model_file(path, model_file(model, metadata));
}

SkinposeModel model_from_file(const ModelFile& file, const std::string& source) {
  SkinposeModel model(file.config);
  const torch::NoGradGuard no_grad;
  const auto parameters = model->named_parameters();
  if (parameters.size() != file.parameters.size()) {
    throw InvalidInputError(fmt::format("{}: {} parameters, the config has {}", source, file.parameters.size(), parameters.size()));
  }
  for (const auto& item : parameters) {
    const WeightArray& array = file.parameter(item.key(), source);
    if (array.shape != item.value().sizes().vec()) {
      throw InvalidInputError(fmt::format("{}: weights do not match the config ({} is {} in the file, {} in the config)", source, item.key(),
                                          fmt::join(array.shape, "x"), fmt::join(item.value().sizes().vec(), "x")));
    }
    item.value().copy_(torch::from_blob(const_cast<float*>(array.values.data()), item.value().sizes(), torch::kFloat32));
  }
  return model;
}

namespace {

/// Formats 1 and 2: a LibTorch archive with the version, config, metadata and (2) the
/// weights' fingerprint beside the weights.
LoadedModel load_libtorch_model(const std::filesystem::path& path) {
  const std::string source = path.string();
  torch::serialize::InputArchive archive;
  try {
    archive.load_from(source, torch::Device(torch::kCPU));  // a model trained on a GPU loads here too
  } catch (const c10::Error& error) {
    throw ParseError(fmt::format("{}: not a skinpose model file (truncated or another format)", source));
  }
  torch::Tensor version;
  torch::Tensor config_text;
  torch::Tensor metadata_text;
  if (!archive.try_read("skinpose_format_version", version) || !archive.try_read("skinpose_config", config_text)) {
    throw ParseError(fmt::format("{}: not a skinpose model file (no format version or config)", source));
  }
  const int64_t format = version.item<int64_t>();
  if (format != kFingerprintedLibTorchFormatVersion && format != kUnfingerprintedModelFormatVersion) {
    throw InvalidInputError(fmt::format("{}: model format version {}, this skinpose reads version {}", source, format, kModelFormatVersion));
  }
  LoadedModel loaded;
  NetworkConfig config;
  try {
    config = config_from_json(nlohmann::json::parse(tensor_text(config_text)));
    loaded.metadata = archive.try_read("skinpose_metadata", metadata_text) ? nlohmann::json::parse(tensor_text(metadata_text)) : nlohmann::json::object();
  } catch (const nlohmann::json::exception& error) {
    throw ParseError(fmt::format("{}: corrupt model config", source));
  } catch (const InvalidInputError& error) {
    throw InvalidInputError(fmt::format("{}: {}", source, error.what()));
  }
  loaded.model = SkinposeModel(config);
  try {
    torch::serialize::InputArchive weights;
    archive.read("weights", weights);
    load_weights(loaded.model, weights, source);
  } catch (const c10::Error& error) {
    throw InvalidInputError(fmt::format("{}: weights do not match the config ({})", source, first_line(error.what())));
  }
  torch::Tensor fingerprint;
  if (format == kFingerprintedLibTorchFormatVersion) {
    if (!archive.try_read("skinpose_weights_fingerprint", fingerprint) ||
        static_cast<std::uint64_t>(fingerprint.item<int64_t>()) != weights_fingerprint(*loaded.model)) {
      throw ParseError(fmt::format("{}: damaged model file: its weights do not match their checksum", source));
    }
  }
  return loaded;
}

}  // namespace

LoadedModel load_model(const std::filesystem::path& path) {
  try {
    const ModelFile file = read_model_file(path);
    return {model_from_file(file, path.string()), file.metadata};
  } catch (const LibTorchModelFileError&) {
    return load_libtorch_model(path);
  }
}

}  // namespace skinpose
