#pragma once
/// \file trainer.h
/// The seed's three-stage training (§4; one stage's step is training_step.h), on pairs
/// generated on the fly in a background thread, with validation, a JSONL log, atomic
/// checkpoints and exact resumption; data-parallel over several processes (data_parallel.h).

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "skinpose/data/pair_generator.h"
#include "skinpose/forward/network_config.h"
#include "skinpose/train/training_step.h"

namespace skinpose {

struct TrainOptions {
  std::filesystem::path out;           ///< the model file; OUT.ckpt, OUT.best and OUT.log.jsonl beside it
  std::vector<int> stages = {1, 2, 3};
  std::vector<long long> steps = {3000, 5000, 2000};  ///< per stage, same length as `stages`
  int batch = 4;
  bool resume = false;                 ///< continue from OUT.ckpt exactly
  long long stop_after = -1;           ///< end this run after so many steps (checkpointed); -1: run to the end
  std::filesystem::path init;          ///< start from this model file's weights (optional; ignored when resuming)
  std::filesystem::path init_rigging;  ///< start the rigging net only from this model file (same rigging shapes)
  /// start every weight whose name and shape match from this model file, which may have
  /// another skeleton: the mesh encoders and the skeleton convolutions (whose weights do not
  /// depend on the joint count) carry over, the per-joint outputs start fresh
  std::filesystem::path init_shared;
  std::string device = "cpu";
  std::uint64_t seed = 1;              ///< training pairs; validation uses a seed derived from it
  std::uint64_t validation_seed = 0;   ///< 0: derived from `seed`; fix it to compare stretches of one run
  int validation_pairs = 16;
  long long validate_every = 250;
  long long log_every = 10;
  double gradient_clip = 1.0;
  double learning_rate_scale = 1.0;    ///< multiplies every stage's paper learning rate
  long long warmup_steps = 0;          ///< linear learning-rate warm-up at the start of every stage (CosineSchedule)
  bool paper_weight_loss = false;      ///< eq. (17) alone, without the dense support term
  bool ground_truth_top_k = false;     ///< StageSettings::ground_truth_top_k (the paper's GTidx)
  bool show_progress = true;
  NetworkConfig network = NetworkConfig::standard();
  nlohmann::json data_description;     ///< recorded in the model file
  /// Data-parallel run (not owned; null: this process alone). Rank r of W trains on pairs
  /// (s·W + r)·B … (s·W + r)·B + B − 1 of step s's stream: together the ranks see exactly
  /// the pairs of one process with batch W·B, whatever W is. Rank 0 alone validates, logs and
  /// writes files; a resumed run may use another world size.
  DataParallel* parallel = nullptr;
  /// Steps between checks that every replica holds the same weights; 0: at each validation.
  long long replica_check_every = 0;
};

struct ValidationResult {
  double pmd = 0;           ///< (1/3V)Σ‖Δv‖², bbox-centred (docs/design.md §6)
  double identity_pmd = 0;  ///< the same for the source unchanged
  double joint_error_mm = 0;
  double weight_l1 = 0;     ///< mean over vertices of Σ_j |W − Ŵ|
};

/// Validation on the training distribution and, where given, on the native protocol.
struct Validation {
  ValidationResult generated;
  ValidationResult native;
  bool has_native = false;
};

/// Where training pairs come from: one generator per vertex subset (batch s draws all its
/// pairs from one of them, chosen by the stage's seed and s), and the fixed validation sets.
struct TrainingData {
  std::vector<std::shared_ptr<const PairGenerator>> generators;
  std::shared_ptr<const PairGenerator> validation;         ///< the training distribution at the network's own subset
  std::shared_ptr<const PairGenerator> native_validation;  ///< optional: the native protocol (tuning pairs, never a test seed)
  /// Generators of box figures (body/box_figure.h), drawn for a share `box_share` of the
  /// batches; empty: every batch comes from `generators`.
  std::vector<std::shared_ptr<const PairGenerator>> box_generators;
  double box_share = 0.0;
  /// Generators of low-poly bodies (a few hundred vertices, midpoint-subdivided as
  /// prepare_mesh brings such a file to the networks), drawn for a share `low_poly_share`.
  std::vector<std::shared_ptr<const PairGenerator>> low_poly_generators;
  double low_poly_share = 0.0;
  /// Generators of artist-skinned characters (body/artist_body.h), one a mesh, drawn for a
  /// share `artist_share`.
  std::vector<std::shared_ptr<const PairGenerator>> artist_generators;
  double artist_share = 0.0;
};

/// The generator batch `step` of the stage stream `seed` draws from: a box figure's with
/// probability `box_share`, a low-poly body's with `low_poly_share`, an artist's character's
/// with `artist_share`, otherwise one of
/// `generators`; within each kind uniformly.
const PairGenerator& batch_generator(const TrainingData& data, std::uint64_t seed, long long step);

/// `--stage all`'s steps: `steps` split 30/50/20 over stages 1, 2 and 3, each at least 1.
std::vector<long long> split_over_stages(long long steps);

/// Runs the stages; returns the last validation. Throws skinpose errors for bad options or
/// an unreadable checkpoint.
Validation train(const TrainOptions& options, const TrainingData& data);

}  // namespace skinpose
