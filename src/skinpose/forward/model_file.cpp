#include "skinpose/forward/model_file.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "skinpose/util/fingerprint.h"
#include "skinpose/util/json_file.h"
#include "skinpose/util/npz.h"
#include "skinpose/util/zip_archive.h"
#include "skinpose/version.h"

namespace skinpose {

namespace {

constexpr const char* kHeaderEntry = "skinpose_model.json";

std::string weight_entry(const std::string& name) { return "weights/" + name + ".npy"; }

/// A LibTorch archive holds its pickled object tree as "<archive>/data.pkl".
bool is_libtorch_archive(const std::map<std::string, std::string>& entries) {
  for (const auto& [name, bytes] : entries) {
    if (name.ends_with("/data.pkl")) return true;
  }
  return false;
}

}  // namespace

const WeightArray& ModelFile::parameter(const std::string& name, const std::string& file) const {
  for (const auto& [key, array] : parameters) {
    if (key == name) return array;
  }
  throw InvalidInputError(fmt::format("{}: no parameter {} (the file does not match its config)", file, name));
}

std::uint64_t parameters_fingerprint(const std::vector<std::pair<std::string, WeightArray>>& parameters) {
  Fingerprint fingerprint;
  for (const auto& [name, array] : parameters) {
    fingerprint.add(name.data(), name.size());
    fingerprint.add(array.shape.data(), array.shape.size() * sizeof(std::int64_t));
    fingerprint.add(array.values.data(), array.values.size() * sizeof(float));
  }
  return fingerprint.value();
}

void write_model_file(const std::filesystem::path& path, const ModelFile& model) {
  nlohmann::json header = {{"format_version", kModelFormatVersion},
                           {"skinpose_version", kVersion},
                           {"config", config_to_json(model.config)},
                           {"metadata", model.metadata},
                           {"parameters", nlohmann::json::array()},
                           {"weights_fingerprint", fmt::format("{:016x}", parameters_fingerprint(model.parameters))}};
  std::vector<std::pair<std::string, std::string>> entries;
  entries.emplace_back(kHeaderEntry, "");
  for (const auto& [name, array] : model.parameters) {
    header["parameters"].push_back(name);
    NpyArray npy;
    npy.shape = array.shape;
    npy.values.assign(array.values.begin(), array.values.end());
    entries.emplace_back(weight_entry(name), encode_npy(npy, NpyType::float32));
  }
  entries.front().second = header.dump(1);
  write_zip_entries(path, entries);
}

ModelFile read_model_file(const std::filesystem::path& path) {
  const std::string source = path.string();
  std::map<std::string, std::string> entries;
  try {
    entries = read_zip_entries(path);
  } catch (const NotAZipArchiveError&) {
    throw ParseError(fmt::format("{}: not a skinpose model file (truncated or another format)", source));
  } catch (const ParseError& error) {
    const std::string what = error.what();
    const std::string detail = what.starts_with(source + ": ") ? what.substr(source.size() + 2) : what;
    throw ParseError(fmt::format("{}: damaged model file: {}", source, detail));
  }
  const auto header_entry = entries.find(kHeaderEntry);
  if (header_entry == entries.end()) {
    if (is_libtorch_archive(entries)) {
      throw LibTorchModelFileError(fmt::format("{}: model format 1 or 2 (a LibTorch archive); `skinpose upgrade-model {} -o NEW` rewrites it as format {}",
                                               source, source, kModelFormatVersion));
    }
    throw ParseError(fmt::format("{}: not a skinpose model file (no {})", source, kHeaderEntry));
  }
  ModelFile model;
  std::vector<std::string> names;
  std::string stored_fingerprint;
  try {
    const nlohmann::json header = nlohmann::json::parse(header_entry->second);
    const int format = json_int(header.at("format_version"));
    model.written_by = header.value("skinpose_version", "");
    if (format != kModelFormatVersion) {
      const std::string writer = model.written_by.empty() ? "" : fmt::format(" (written by skinpose {})", model.written_by);
      throw InvalidInputError(fmt::format("{}: model format version {}{}, this skinpose {} reads version {}", source, format, writer, kVersion,
                                          kModelFormatVersion));
    }
    model.config = config_from_json(header.at("config"));
    model.metadata = header.value("metadata", nlohmann::json::object());
    names = header.at("parameters").get<std::vector<std::string>>();
    stored_fingerprint = header.at("weights_fingerprint").get<std::string>();
  } catch (const nlohmann::json::exception&) {
    throw ParseError(fmt::format("{}: corrupt model header", source));
  } catch (const InvalidInputError& error) {
    if (std::string(error.what()).starts_with(source)) throw;
    throw InvalidInputError(fmt::format("{}: {}", source, error.what()));
  }
  for (const std::string& name : names) {
    const auto entry = entries.find(weight_entry(name));
    if (entry == entries.end()) throw ParseError(fmt::format("{}: truncated: no weights for {}", source, name));
    NpyArray npy = parse_npy(entry->second, fmt::format("{}: damaged model file: weights {}", source, name));
    WeightArray array;
    array.shape = std::move(npy.shape);
    array.values.assign(npy.values.begin(), npy.values.end());
    model.parameters.emplace_back(name, std::move(array));
  }
  if (fmt::format("{:016x}", parameters_fingerprint(model.parameters)) != stored_fingerprint) {
    throw ParseError(fmt::format("{}: damaged model file: its weights do not match their checksum", source));
  }
  return model;
}

}  // namespace skinpose
