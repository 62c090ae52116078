#pragma once
/// \file cross_characters.h
/// The cross-character benchmark (issue 38 §1): one character posed like another, which is
/// what most users want, on characters nobody here made. Each character, at rest, is posed
/// like frames of every other character's animation. No mesh is the truth there, so the score
/// is by limb (limb_directions.h): the angle between each limb of the result and the same limb
/// of the reference, each measured from its own file's skin, in a frame they share (Y up, +Z
/// front, as each file reads). The identity baseline is the source's own limbs at rest.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "skinpose/eval/limb_directions.h"
#include "skinpose/infer/pose_transfer.h"
#include "skinpose/mesh/mesh.h"

namespace skinpose {

struct CrossCharacterOptions {
  std::vector<std::filesystem::path> characters;  ///< at least two animated, skinned files (first animation)
  std::vector<std::filesystem::path> models;      ///< at least one
  /// Frames of each reference's animation every other character is posed like, spread evenly
  /// over it (at (k + ½)/n of its length).
  int frames_per_reference = 3;
  double frames_per_second = 10;  ///< of the playback the frames are drawn from
  /// How each pair is transferred; its frames and names are each character's own.
  PoseTransferOptions transfer;
  bool keep_meshes = false;  ///< keep every pair's meshes for pictures (CrossCharacterReport::pair_meshes)
  bool show_progress = true;
};

/// One pair: the mean limb angle, in degrees, over the limbs both characters have.
struct CrossPairScore {
  int source = 0, reference = 0;  ///< indices into CrossCharacterReport::characters
  double reference_time = 0;      ///< seconds into the reference's animation
  int limbs = 0;                  ///< limbs compared
  double identity_degrees = 0;    ///< the source at rest against the reference
  std::vector<double> model_degrees;  ///< [models]
};

struct CrossCharacterReport {
  std::vector<std::string> characters, models;
  std::vector<std::vector<std::string>> character_limbs;  ///< [characters] the limbs each file's skin gives
  std::vector<CrossPairScore> pairs;
  /// With keep_meshes, per pair: source, reference, the first model's result, in the
  /// networks' frame (Y up, meters).
  std::vector<std::array<Mesh, 3>> pair_meshes;

  double mean_degrees(std::size_t model) const;  ///< model: an index into models, or models.size() for identity
  double median_degrees(std::size_t model) const;
  int pairs_beating_identity(std::size_t model) const;
  /// The first model's `count` worst pairs against identity (most degrees past it), worst first.
  std::vector<std::size_t> worst_pairs(std::size_t count) const;
};

/// Throws InvalidInputError naming the file where a character has no skin, no animation or
/// fewer than two limbs its names give.
CrossCharacterReport evaluate_cross_characters(const CrossCharacterOptions& options);

/// Per model and identity: mean and median degrees, pairs beating identity; then a row per
/// character as source and as reference; then the ten worst pairs.
std::string format_cross_report(const CrossCharacterReport& report);
nlohmann::json cross_report_json(const CrossCharacterReport& report);

}  // namespace skinpose
