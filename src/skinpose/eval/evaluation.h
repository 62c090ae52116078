#pragma once
/// \file evaluation.h
/// The evaluation report (the seed's Tables 1–2 on our data): every method on the same
/// generated pairs, one row each, with docs/design.md §6's metrics averaged over pairs.
///   model rows      the full pipeline of `transfer_pose` with each model given
///   N(D)            skeleton LBS: bone-aligning transforms between the first model's
///                   predicted source and reference skeletons, applied with its predicted
///                   source weights (the seed's N(D), Yang et al. 2023)
///   oracle rig+N(D) the same with the ground-truth rigs: what the learned transform adds
///   identity        the source unchanged
/// With self pairs, each model row also says how far a source posed like itself moves.

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "skinpose/infer/pose_transfer.h"

namespace skinpose {

struct MethodScores {
  std::string method;
  double pmd = 0, edge_length = 0, chamfer = 0, max_distance = 0;  ///< meters², meters², meters², meters
  double median_pmd = 0;  ///< the median pair's PMD: the error is uneven across pairs
  double torn = 0;        ///< fraction of edges more than 2× longer or shorter than the truth's
  double joint_error_mm = -1;  ///< source rig; -1 where the method has no rig of its own
  double weight_l1 = -1;
  double seconds_per_pair = 0;
  /// The source posed like itself (EvaluationOptions::self_pairs): RMS distance to the
  /// source, mm per metre of its size (largest bounding-box extent: a person's height, an
  /// animal's length), mean over pairs; -1 where not measured.
  double self_rms_mm_per_m = -1;
  std::vector<double> pair_pmd;  ///< [pairs] each pair's PMD, in the manifest's order
  std::vector<double> pair_torn; ///< [pairs] each pair's torn fraction, in the same order
};

struct EvaluationOptions {
  std::filesystem::path pairs;               ///< a folder written by `skinpose generate`
  std::vector<std::filesystem::path> models; ///< at least one
  int max_pairs = -1;                        ///< -1: all
  /// How each pair is transferred; generated pairs are read in meters, and its names are
  /// each pair's files.
  PoseTransferOptions transfer;
  /// Gaussian noise on the reference, the paper's Fig. 12: σ as a fraction of the reference's
  /// height (its vertical extent), on every coordinate. Each pair draws the same unit noise
  /// at every σ, so a sweep over σ is one smooth curve per pair.
  double reference_noise = 0;
  bool noise_on_source = false;  ///< the same σ on the source too, of its own height
  bool self_pairs = false;       ///< also pose each source like itself (a second transfer per pair and model)
  bool keep_results = false;     ///< keep the first model's result of every pair (EvaluationReport::results)
  bool show_progress = true;
};

/// How a method's pairs stand against leaving the source unchanged, pair by pair: a mean
/// cannot show that one pair in three is wrong.
struct PairOutcomes {
  int pairs = 0;
  int within_tenth = 0;  ///< PMD at or below identity's / 10
  int within_third = 0;  ///< at or below identity's / 3
  int worse = 0;         ///< above identity's
};

/// Counts over pairs of `method` against `identity` (each a pair's PMD, in the same order).
PairOutcomes pair_outcomes(const std::vector<double>& method, const std::vector<double>& identity);

/// The `count` pairs with the highest PMD / identity, worst first (ties: the earlier pair).
std::vector<std::size_t> worst_pairs(const std::vector<double>& method, const std::vector<double>& identity, std::size_t count);

/// How the real-character reports name a model file: its folder and name ("s23/model.pt").
std::string model_label(const std::filesystem::path& path);

/// How many worst pairs the report lists and pictures.
inline constexpr std::size_t kWorstPairs = 10;

struct EvaluationReport {
  std::string protocol;  ///< the data set's: "generated" or "native" (docs/training_data.md)
  int pairs = 0;
  double reference_noise = 0;  ///< EvaluationOptions::reference_noise
  std::vector<MethodScores> rows;
  /// Each pair's name (its source file, relative to the set's folder), in the manifest's order.
  std::vector<std::string> pair_names;
  /// With EvaluationOptions::keep_results: the first model's posed source of each pair.
  std::vector<Vertices> results;
  /// The first pair's reference as the methods met it (noise and all), and the first
  /// model's result on it: for pictures.
  Mesh first_reference, first_result;
};

EvaluationReport evaluate(const EvaluationOptions& options);

/// The report at each noise level σ (EvaluationOptions::reference_noise), in order.
std::vector<EvaluationReport> evaluate_noise(EvaluationOptions options, const std::vector<double>& levels);

/// PMD against σ: one row per method, one column per level.
std::string format_noise_table(const std::vector<EvaluationReport>& reports);

/// A fixed-width table in the seed's units (PMD, EL, CD ×1e-4; MaxDist ×1e-1), then each
/// method's pairs against identity and the first model's worst pairs.
std::string format_report(const EvaluationReport& report);
nlohmann::json report_json(const EvaluationReport& report);

}  // namespace skinpose
