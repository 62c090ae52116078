#include "skinpose/nn/skinpose_model.h"

#include <fmt/format.h>
#include <torch/serialize/input-archive.h>
#include <torch/serialize/output-archive.h>

#include "skinpose/util/atomic_file.h"
#include "skinpose/util/error.h"
#include "skinpose/util/read_file.h"

namespace skinpose {

namespace {

torch::Tensor text_tensor(const std::string& text) {
  return torch::from_blob(const_cast<char*>(text.data()), {static_cast<int64_t>(text.size())}, torch::kUInt8).clone();
}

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

void save_model(const std::filesystem::path& path, SkinposeModel& model, const nlohmann::json& metadata) {
  torch::serialize::OutputArchive archive;
  archive.write("skinpose_format_version", torch::tensor(static_cast<int64_t>(kModelFormatVersion)));
  archive.write("skinpose_config", text_tensor(config_to_json(model->config()).dump()));
  archive.write("skinpose_metadata", text_tensor(metadata.dump()));
  torch::serialize::OutputArchive weights;
  model->save(weights);
  archive.write("weights", weights);
  write_file_atomically(path, [&](std::ostream& stream) { archive.save_to(stream); });
}

LoadedModel load_model(const std::filesystem::path& path) {
  const std::string source = path.string();
  require_readable_file(path);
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
  if (version.item<int64_t>() != kModelFormatVersion) {
    throw InvalidInputError(fmt::format("{}: model format version {}, this skinpose reads version {}", source, version.item<int64_t>(), kModelFormatVersion));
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
    loaded.model->load(weights);
  } catch (const c10::Error& error) {
    throw InvalidInputError(fmt::format("{}: weights do not match the config ({})", source, first_line(error.what())));
  }
  return loaded;
}

}  // namespace skinpose
