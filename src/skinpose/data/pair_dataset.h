#pragma once
/// \file pair_dataset.h
/// Test sets on disk (docs/design.md §4): DIR/manifest.json and, per pair NNNNN,
/// NNNNN_source.obj, NNNNN_reference.obj, NNNNN_target.obj (target in source vertex order),
/// NNNNN_source.rig.json and NNNNN_reference.rig.json. Any tool can read it.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "skinpose/data/pair_generator.h"

namespace skinpose {

struct PairDatasetOptions {
  int pairs = 100;
  std::uint64_t seed = 1;
  int threads = 1;
  bool show_progress = true;
  /// Recorded in the manifest: "generated" (our training distribution) or "native"
  /// (native_protocol_options()); eval reports it.
  std::string protocol = "generated";
};

/// Generates and writes the pairs, then the manifest (last, so a folder with a manifest is
/// complete). The manifest records the seed, the body, the generator options and every
/// pair's shape and pose parameters. Creates the folder; files are written atomically.
void write_pair_dataset(const std::filesystem::path& directory, const PairGenerator& generator, const PairDatasetOptions& options);

/// A motion as files: DIR/source.obj, DIR/frames/NNNNN.obj (the reference sequence) and
/// DIR/targets/NNNNN.obj (the ground truth per frame). Files are written atomically.
void write_motion(const std::filesystem::path& directory, const Motion& motion);

/// One pair of a data set as files.
struct PairFiles {
  std::filesystem::path source, reference, target, source_rig, reference_rig;
};

/// The pairs listed in DIR/manifest.json. Throws IoError/ParseError naming the manifest.
std::vector<PairFiles> read_pair_manifest(const std::filesystem::path& directory);
/// The manifest's protocol ("generated" for sets written before protocols existed).
std::string read_pair_protocol(const std::filesystem::path& directory);

}  // namespace skinpose
