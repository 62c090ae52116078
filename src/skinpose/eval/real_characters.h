#pragma once
/// \file real_characters.h
/// The real-character benchmark (issue 12 §3): characters nobody here made, posed by their
/// own animations. For each animated file the source is frame a, the reference and the
/// target are frame b, the truth coming from the file's own playback (io/animation.h), so
/// the score is what a user meets, with no generator of ours anywhere. Pairs are drawn where
/// the pose changes by at least `min_change` of the height; self pairs (reference = source)
/// show how much a transfer distorts a character it should leave alone.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "skinpose/eval/part_integrity.h"
#include "skinpose/infer/pose_transfer.h"
#include "skinpose/mesh/mesh.h"

namespace skinpose {

struct RealCharacterOptions {
  std::vector<std::filesystem::path> characters;  ///< animated files (first animation)
  std::vector<std::filesystem::path> models;      ///< at least one
  int pairs_per_character = 12;
  double frames_per_second = 10;  ///< of the playback the frames are drawn from
  /// A pair's source and target differ by at least this RMS, as a fraction of the height:
  /// below it identity is near perfect and the ratio measures noise.
  double min_change = 0.03;
  std::uint64_t seed = 12;
  /// How each pair is transferred; its frames and names are each character's own.
  PoseTransferOptions transfer;
  bool show_progress = true;
};

/// One pair: errors as RMS vertex distance in mm per metre of the character's height.
struct RealPairScore {
  int character = 0;  ///< index into RealCharacterReport::characters
  double source_time = 0, reference_time = 0;  ///< seconds into the animation
  double identity_rms = 0;                     ///< the source unchanged against the truth
  std::vector<double> model_rms;               ///< [models]
  std::vector<PartIntegrity> model_parts;      ///< [models] whether the result kept the parts whole
};

struct RealCharacterReport {
  std::vector<std::string> characters, models;
  std::vector<RealPairScore> pairs;
  std::vector<std::vector<double>> self_rms;  ///< [models][characters] the self pair's RMS, mm per m
  /// Per character, every pair as pictures take it, four meshes a pair: source, reference,
  /// the first model's result, truth — in the networks' frame (Y up, meters).
  std::vector<std::vector<Mesh>> pair_meshes;

  /// PMD / identity of pair p under model m ((rms / identity rms)²).
  double ratio(std::size_t pair, std::size_t model) const;
  double geometric_mean_ratio(std::size_t model) const;
  int pairs_beating_identity(std::size_t model) const;
  double mean_self_rms(std::size_t model) const;
  /// Broken parts (torn or apart) over all parts of all pairs, under model m.
  double broken_part_share(std::size_t model) const;
};

RealCharacterReport evaluate_real_characters(const RealCharacterOptions& options);

/// Per character and model: pairs, beats identity, geometric mean of PMD / identity, RMS, self
/// RMS, separate parts and the share of them broken (torn or apart) over the pairs; then the
/// totals.
std::string format_real_report(const RealCharacterReport& report);
nlohmann::json real_report_json(const RealCharacterReport& report);

}  // namespace skinpose
