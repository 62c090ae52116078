#pragma once
/// \file model_file.h
/// The model file, read and written without LibTorch. Format 3 is an uncompressed zip
/// (NumPy reads it: `numpy.load(path)`) of
///   skinpose_model.json   {"format_version": 3, "skinpose_version": "0.1.0" (the writer's),
///                          "config": …, "metadata": …,
///                          "parameters": [names, in the networks' order],
///                          "weights_fingerprint": "16 hex digits"}
///   weights/NAME.npy      each parameter, float32, C order
/// Formats 1 and 2 were LibTorch archives: nn/skinpose_model.h still reads them, and
/// `skinpose-networks` rewrites one as format 3 on load-and-save.

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "skinpose/forward/network_config.h"
#include "skinpose/util/error.h"

namespace skinpose {

/// Bumped whenever the file layout or the meaning of a parameter changes.
inline constexpr int kModelFormatVersion = 3;

/// A model file of format 1 or 2: a LibTorch archive this reader does not take.
class LibTorchModelFileError : public InvalidInputError {
 public:
  using InvalidInputError::InvalidInputError;
};

struct WeightArray {
  std::vector<std::int64_t> shape;
  std::vector<float> values;  ///< row-major
};

struct ModelFile {
  NetworkConfig config;
  nlohmann::json metadata = nlohmann::json::object();
  std::vector<std::pair<std::string, WeightArray>> parameters;  ///< in the networks' order
  /// On reading, the version of skinpose that wrote the file (empty: older than 0.1.0);
  /// writing always records this build's version.
  std::string written_by;

  /// The parameter called `name`; InvalidInputError naming `file` when it is missing.
  const WeightArray& parameter(const std::string& name, const std::string& file) const;
};

/// FNV-1a over every parameter's name, shape and values, in order.
std::uint64_t parameters_fingerprint(const std::vector<std::pair<std::string, WeightArray>>& parameters);

/// Writes atomically.
void write_model_file(const std::filesystem::path& path, const ModelFile& model);

/// Throws IoError (missing), ParseError (not a model file, truncated, damaged weights),
/// LibTorchModelFileError (format 1 or 2) or InvalidInputError (another format version, a
/// bad config), naming the file.
ModelFile read_model_file(const std::filesystem::path& path);

}  // namespace skinpose
