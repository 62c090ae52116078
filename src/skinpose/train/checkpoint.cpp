#include "skinpose/train/checkpoint.h"

#include <cstdint>
#include <string>

#include <fmt/format.h>
#include <torch/serialize/input-archive.h>
#include <torch/serialize/output-archive.h>

#include "skinpose/nn/tensor_fingerprint.h"
#include "skinpose/util/atomic_file.h"
#include "skinpose/util/error.h"

namespace skinpose {

void save_checkpoint(const std::filesystem::path& path, SkinposeModel& model, torch::optim::Adam& optimizer, const Checkpoint& checkpoint) {
  torch::serialize::OutputArchive archive;
  archive.write("stage_index", torch::tensor(static_cast<int64_t>(checkpoint.stage_index)));
  archive.write("step", torch::tensor(static_cast<int64_t>(checkpoint.step)));
  archive.write("best", torch::tensor(checkpoint.best, torch::kDouble));
  const std::string config = config_to_json(model->config()).dump();
  archive.write("config", torch::from_blob(const_cast<char*>(config.data()), {static_cast<int64_t>(config.size())}, torch::kUInt8).clone());
  archive.write("weights_fingerprint", torch::tensor(static_cast<int64_t>(weights_fingerprint(*model))));
  torch::serialize::OutputArchive weights, state;
  model->save(weights);
  optimizer.save(state);
  archive.write("weights", weights);
  archive.write("optimizer", state);
  write_file_atomically(path, [&](std::ostream& stream) { archive.save_to(stream); });
}

Checkpoint load_checkpoint(const std::filesystem::path& path, SkinposeModel& model, torch::optim::Adam* optimizer, const torch::Device& device) {
  const std::string name = path.string();
  torch::serialize::InputArchive archive;
  try {
    archive.load_from(name, device);
  } catch (const c10::Error&) {
    throw ParseError(fmt::format("{}: not a skinpose checkpoint (truncated or another format)", name));
  }
  Checkpoint checkpoint;
  // A fresh tensor per read: reading into a defined tensor keeps its dtype and
  // reinterprets the stored bytes (a double read into a long one is garbage).
  const auto read = [&archive](const char* key) {
    torch::Tensor value;
    archive.read(key, value);
    return value;
  };
  try {
    const torch::Tensor bytes = read("config").to(torch::kCPU).contiguous();
    const std::string text(reinterpret_cast<const char*>(bytes.data_ptr<uint8_t>()), static_cast<std::size_t>(bytes.numel()));
    if (nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false) != config_to_json(model->config())) {
      throw InvalidInputError(fmt::format("{}: checkpoint was made with another network config or ablation", name));
    }
    checkpoint.stage_index = read("stage_index").item<int64_t>();
    checkpoint.step = read("step").item<int64_t>();
    checkpoint.best = read("best").item<double>();
    torch::serialize::InputArchive weights;
    archive.read("weights", weights);
    load_weights(model, weights, name);
    if (optimizer != nullptr) {
      torch::serialize::InputArchive state;
      archive.read("optimizer", state);
      optimizer->load(state);
    }
  } catch (const c10::Error& error) {
    const std::string message = error.what();
    throw ParseError(fmt::format("{}: not a skinpose checkpoint ({})", name, message.substr(0, message.find('\n'))));
  }
  // Checkpoints written before fingerprints existed still resume, unchecked.
  torch::Tensor fingerprint;
  if (archive.try_read("weights_fingerprint", fingerprint) && static_cast<std::uint64_t>(fingerprint.item<int64_t>()) != weights_fingerprint(*model)) {
    throw ParseError(fmt::format("{}: damaged checkpoint: its weights do not match their checksum", name));
  }
  return checkpoint;
}

}  // namespace skinpose
