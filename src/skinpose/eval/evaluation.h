#pragma once
/// \file evaluation.h
/// The evaluation report (the seed's Tables 1–2 on our data): every method on the same
/// generated pairs, one row each, with DESIGN §6's metrics averaged over pairs.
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
  int residual_smoothing = kDefaultResidualSmoothing;  ///< PoseTransferOptions::residual_smoothing
  float weight_diffusion = kDefaultWeightDiffusion;  ///< PoseTransferOptions::weight_diffusion
  bool repair_tears = true;                          ///< PoseTransferOptions::repair_tears
  bool detect_facing = false;  ///< FrameOptions::detect_facing, for both meshes
  PoseFitOptions fit = PoseFitOptions{}.with_iterations(kDefaultFitIterations);  ///< PoseTransferOptions::fit (0: the networks alone)
  /// Gaussian noise on the reference, the paper's Fig. 12: σ as a fraction of the reference's
  /// height (its vertical extent), on every coordinate. Each pair draws the same unit noise
  /// at every σ, so a sweep over σ is one smooth curve per pair.
  double reference_noise = 0;
  bool noise_on_source = false;  ///< the same σ on the source too, of its own height
  bool self_pairs = false;       ///< also pose each source like itself (a second transfer per pair and model)
  bool show_progress = true;
};

struct EvaluationReport {
  std::string protocol;  ///< the data set's: "generated" or "native" (docs/training_data.md)
  int pairs = 0;
  double reference_noise = 0;  ///< EvaluationOptions::reference_noise
  std::vector<MethodScores> rows;
  /// The first pair's reference as the methods met it (noise and all), and the first
  /// model's result on it: for pictures.
  Mesh first_reference, first_result;
};

EvaluationReport evaluate(const EvaluationOptions& options);

/// The report at each noise level σ (EvaluationOptions::reference_noise), in order.
std::vector<EvaluationReport> evaluate_noise(EvaluationOptions options, const std::vector<double>& levels);

/// PMD against σ: one row per method, one column per level.
std::string format_noise_table(const std::vector<EvaluationReport>& reports);

/// A fixed-width table in the seed's units (PMD, EL, CD ×1e-4; MaxDist ×1e-1).
std::string format_report(const EvaluationReport& report);
nlohmann::json report_json(const EvaluationReport& report);

}  // namespace skinpose
