#include "skinpose/train/trainer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>

#include <fmt/format.h>
#include <torch/cuda.h>
#include <torch/types.h>
#include <torch/optim/adam.h>

#include "skinpose/nn/mesh_topology.h"
#include "skinpose/nn/skinpose_model.h"
#include "skinpose/train/batch_prefetcher.h"
#include "skinpose/train/checkpoint.h"
#include "skinpose/train/cosine_schedule.h"
#include "skinpose/train/training_log.h"
#include "skinpose/train/training_batch.h"
#include "skinpose/train/training_step.h"
#include "skinpose/util/error.h"
#include "skinpose/util/notice.h"
#include "skinpose/util/progress_bar.h"

namespace skinpose {

namespace {

/// PMD, joint error and weight error on the fixed validation batches (docs/design.md §6).
ValidationResult validate(SkinposeModel& model, const std::vector<TrainingBatch>& batches) {
  const torch::NoGradGuard no_grad;
  double pmd = 0, identity = 0, joints = 0, weights = 0;
  long long samples = 0;
  for (const TrainingBatch& batch : batches) {
    const int b = batch.size();
    const PosePrediction posed = model->pose(batch.input, {.rigs = RigSource::frozen});
    const torch::Tensor source_joints = posed.rigs.joints.narrow(0, 0, b), source_weights = posed.rigs.weights.narrow(0, 0, b);
    torch::Tensor predicted = posed.posed;
    // Metrics compare bbox-centred meshes.
    predicted = predicted - 0.5 * (std::get<0>(predicted.max(1, true)) + std::get<0>(predicted.min(1, true)));
    pmd += (predicted - batch.target).pow(2).mean({1, 2}).sum().item<double>();
    identity += (batch.input.source_vertices - batch.target).pow(2).mean({1, 2}).sum().item<double>();
    joints += (source_joints - batch.source_joints).norm(2, -1).mean(1).sum().item<double>();
    weights += (source_weights - batch.source_weights).abs().sum(-1).mean(1).sum().item<double>();
    samples += b;
  }
  const double n = static_cast<double>(std::max(samples, 1LL));
  return {pmd / n, identity / n, 1000.0 * joints / n, weights / n};
}

nlohmann::json validation_json(const ValidationResult& v) {
  return {{"pmd_1e4", v.pmd * 1e4}, {"identity_pmd_1e4", v.identity_pmd * 1e4}, {"joint_error_mm", v.joint_error_mm}, {"weight_l1", v.weight_l1}};
}

nlohmann::json validation_json(const Validation& v) {
  nlohmann::json json = validation_json(v.generated);
  if (v.has_native) json["native"] = validation_json(v.native);
  return json;
}

/// What a stage optimises for its "best" checkpoint: the rig in stage 1, the transfer after;
/// on the native protocol where there is one (judged outside the training distribution).
double objective(const Validation& validation, const StageSettings& stage) {
  const ValidationResult& v = validation.has_native ? validation.native : validation.generated;
  return stage.train_transfer ? v.pmd : v.joint_error_mm / 1000.0 + 0.01 * v.weight_l1;
}

std::vector<TrainingBatch> validation_batches(const PairGenerator& generator, std::uint64_t seed, int pairs, int batch, int joints, int knn,
                                              const torch::Device& device) {
  std::vector<TrainingBatch> batches;
  for (int first = 0; first < pairs; first += batch) {
    const int count = std::min(batch, pairs - first);
    batches.push_back(make_training_batch(generator.generate_batch(seed, static_cast<std::uint64_t>(first), count, 2), joints, knn).to(device));
  }
  return batches;
}

std::filesystem::path beside(const std::filesystem::path& out, const char* suffix) {
  std::filesystem::path path = out;
  path += suffix;
  return path;
}

/// Copies every parameter of `from` into `to`, which must have each by name and shape.
void copy_parameters(const torch::nn::Module& from, torch::nn::Module& to, const std::filesystem::path& file, const char* flag) {
  const torch::NoGradGuard no_grad;
  auto into = to.named_parameters();
  for (const auto& item : from.named_parameters()) {
    torch::Tensor* target = into.find(item.key());
    if (target == nullptr || target->sizes() != item.value().sizes()) {
      throw InvalidInputError(fmt::format("{}: {} model's network differs ({})", file.string(), flag, item.key()));
    }
    target->copy_(item.value());
  }
}

/// Copies what fits and says how much that was.
void copy_matching_parameters(const torch::nn::Module& from, torch::nn::Module& to, const std::filesystem::path& file) {
  const torch::NoGradGuard no_grad;
  auto into = to.named_parameters();
  std::size_t copied = 0;
  for (const auto& item : from.named_parameters()) {
    torch::Tensor* target = into.find(item.key());
    if (target == nullptr || target->sizes() != item.value().sizes()) continue;
    target->copy_(item.value());
    ++copied;
  }
  if (copied == 0) throw InvalidInputError(fmt::format("{}: --init-shared: no weight of that model fits this network", file.string()));
  notice(fmt::format("--init-shared {}: {} of {} weight tensors copied{}", file.string(), copied, into.size(), copied < into.size() ? "; the rest start fresh" : ""));
}

}  // namespace

const PairGenerator& batch_generator(const TrainingData& data, std::uint64_t seed, long long step) {
  // The pick depends on the step alone (every rank's shard has the same vertex count), and
  // without box figures or low-poly bodies it is what it always was, so older runs resume
  // onto the same pairs.
  const std::uint64_t draw = item_seed(seed ^ 0x737562736574ull, static_cast<std::uint64_t>(step));
  const double uniform = static_cast<double>(item_seed(seed ^ 0x626f78ull, static_cast<std::uint64_t>(step)) >> 11) * 0x1.0p-53;
  const double boxes = data.box_generators.empty() ? 0.0 : data.box_share;
  if (uniform < boxes) return *data.box_generators[draw % data.box_generators.size()];
  const double low_poly = data.low_poly_generators.empty() ? 0.0 : data.low_poly_share;
  if (uniform < boxes + low_poly) return *data.low_poly_generators[draw % data.low_poly_generators.size()];
  if (!data.artist_generators.empty() && uniform < boxes + low_poly + data.artist_share) return *data.artist_generators[draw % data.artist_generators.size()];
  return *data.generators[draw % data.generators.size()];
}

std::vector<long long> split_over_stages(long long steps) {
  const auto part = [&](double fraction) { return std::max(1LL, static_cast<long long>(std::llround(fraction * static_cast<double>(steps)))); };
  return {part(0.3), part(0.5), part(0.2)};
}

namespace {

/// The weights a run starts from: fresh by --seed, then --init, --init-shared, --init-rigging
/// (a resumed run's checkpoint holds every weight, so those are not read).
SkinposeModel starting_model(const TrainOptions& options) {
  // The initial weights follow --seed: a run started again from scratch is the same run.
  torch::manual_seed(options.seed);
  SkinposeModel model(options.network);
  if (!options.init.empty() && !options.resume) {
    const LoadedModel initial = load_model(options.init);
    // The resolution meshes are resampled to is no weight: a model may go on at another one.
    nlohmann::json before = config_to_json(initial.model->config()), now = config_to_json(options.network);
    before.erase("network_vertices");
    now.erase("network_vertices");
    if (before != now) throw InvalidInputError(fmt::format("{}: --init model has another network config", options.init.string()));
    copy_parameters(*initial.model, *model, options.init, "--init");
  }
  if (!options.init_shared.empty() && !options.resume) copy_matching_parameters(*load_model(options.init_shared).model, *model, options.init_shared);
  if (!options.init_rigging.empty() && !options.resume) {
    const LoadedModel initial = load_model(options.init_rigging);
    copy_parameters(*initial.model->rigging, *model->rigging, options.init_rigging, "--init-rigging");
  }
  return model;
}

/// The fixed validation pairs (rank 0's alone): the training distribution's and the native
/// protocol's.
struct ValidationSets {
  std::vector<TrainingBatch> generated, native;

  Validation run(SkinposeModel& model) const {
    Validation v;
    v.generated = validate(model, generated);
    v.has_native = !native.empty();
    if (v.has_native) v.native = validate(model, native);
    return v;
  }
};

ValidationSets validation_sets(const TrainOptions& options, const TrainingData& data, bool leader, const torch::Device& device) {
  if (!leader) return {};
  const std::uint64_t seed = mix_seed((options.validation_seed != 0 ? options.validation_seed : options.seed) ^ 0x76616c6964ull);
  const int joints = options.network.joint_count();
  ValidationSets sets;
  sets.generated = validation_batches(*data.validation, seed, options.validation_pairs, options.batch, joints, options.network.knn, device);
  if (data.native_validation) {
    sets.native = validation_batches(*data.native_validation, seed, options.validation_pairs, options.batch, joints, options.network.knn, device);
  }
  return sets;
}

/// What one run shares across its stages.
struct Run {
  const TrainOptions& options;
  const TrainingData& data;
  SkinposeModel& model;
  const ValidationSets& validation;
  torch::Device device;
  std::filesystem::path checkpoint_path;
  std::ofstream& log;
  std::chrono::steady_clock::time_point started;
  DataParallel* parallel;
  bool leader;
  int shard, shards;
  Validation last;
  long long steps_this_run = 0;
};

/// Stage `index` of the run from `position` (a resumed stage from its checkpoint's step),
/// validating and checkpointing as it goes. Returns false where --stop-after ended the run.
bool run_stage(Run& run, std::size_t index, const Checkpoint& position) {
  const TrainOptions& options = run.options;
  SkinposeModel& model = run.model;
  StageSettings stage = stage_settings(options.stages[index]);
  stage.learning_rate *= options.learning_rate_scale;
  stage.weight_support = !options.paper_weight_loss;
  stage.ground_truth_top_k = options.ground_truth_top_k;
  const long long steps = options.steps[index];
  torch::optim::Adam optimizer(stage_parameters(model, stage), torch::optim::AdamOptions(stage.learning_rate));
  long long step = 0;
  double best = 1e30;
  if (options.resume && static_cast<long long>(index) == position.stage_index) {
    const Checkpoint again = load_checkpoint(run.checkpoint_path, model, &optimizer, run.device);
    step = again.step;
    best = again.best;
  }
  const CosineSchedule schedule(stage.learning_rate, steps, 0.0, options.warmup_steps);
  const std::uint64_t stage_seed = mix_seed(options.seed + 1000003ull * static_cast<std::uint64_t>(stage.stage));
  // Batch s holds pairs s·B … s·B+B−1 of the stage's stream (one rank's shard of them when
  // data-parallel); its vertex subset depends on the step alone, so every rank's shard
  // has the same vertex count.
  const int batch = options.batch, knn = options.network.knn, joints = options.network.joint_count();
  const TrainingData& data = run.data;
  const int shard = run.shard, shards = run.shards;
  BatchPrefetcher batches(
      [&data, stage_seed, batch, shard, shards, joints, knn](long long s) {
        const PairGenerator& generator = batch_generator(data, stage_seed, s);
        const auto first_pair = static_cast<std::uint64_t>((s * shards + shard) * batch);
        return make_training_batch(generator.generate_batch(stage_seed, first_pair, batch, 1), joints, knn);
      },
      step, steps);
  ProgressBar progress(fmt::format("stage {}", stage.stage), steps, options.show_progress && run.leader ? stderr : nullptr, step);
  for (; step < steps; ++step) {
    schedule.apply(optimizer, step);
    const TrainingBatch pairs = batches.next().to(run.device);
    const StageLosses losses = training_step(model, optimizer, pairs, stage, options.gradient_clip, run.parallel);
    const long long done = step + 1;
    // The loss of the whole step's pairs: each rank's loss is a mean over an equal shard.
    std::vector<double> terms = {losses.total.item<double>(), losses.weights.item<double>(), losses.joints.item<double>(),
                                 losses.vertices.item<double>(), losses.edges.item<double>()};
    if (run.parallel != nullptr) terms = run.parallel->average(terms);
    if (run.leader && (done % options.log_every == 0 || done == steps)) {
      run.log << nlohmann::json{{"stage", stage.stage}, {"step", done}, {"loss", terms[0]}, {"weights", terms[1]}, {"joints", terms[2]},
                                {"vertices", terms[3]}, {"edges", terms[4]}, {"lr", schedule.rate(step)},
                                {"seconds", std::chrono::duration<double>(std::chrono::steady_clock::now() - run.started).count()}}
                     .dump()
              << '\n' << std::flush;
    }
    progress.update(done, fmt::format("loss {:.3e}", terms[0]));
    ++run.steps_this_run;
    const bool stopped = options.stop_after >= 0 && run.steps_this_run >= options.stop_after;
    const bool validating = done % options.validate_every == 0 || done == steps || stopped;
    if (run.parallel != nullptr && (options.replica_check_every > 0 ? done % options.replica_check_every == 0 : validating)) {
      run.parallel->check_replicas(model->parameters(), fmt::format("after stage {} step {}", stage.stage, done));
    }
    if (validating && run.leader) {
      run.last = run.validation.run(model);
      nlohmann::json line = validation_json(run.last);
      line["stage"] = stage.stage;
      line["step"] = done;
      line["validation"] = true;
      run.log << line.dump() << '\n' << std::flush;
      if (objective(run.last, stage) < best) {
        best = objective(run.last, stage);
        save_model(beside(options.out, ".best"), model, {{"stage", stage.stage}, {"step", done}, {"validation", validation_json(run.last)}});
      }
      const bool stage_done = done == steps;
      save_checkpoint(run.checkpoint_path, model, optimizer,
                      {static_cast<long long>(stage_done ? index + 1 : index), stage_done ? 0 : done, stage_done ? 1e30 : best});
    }
    if (stopped) return false;
  }
  const ValidationResult& shown = run.last.has_native ? run.last.native : run.last.generated;
  progress.finish(fmt::format("{}PMD {:.2f}e-4 (identity {:.2f}e-4), joints {:.1f} mm", run.last.has_native ? "native " : "", shown.pmd * 1e4,
                              shown.identity_pmd * 1e4, shown.joint_error_mm));
  return true;
}

/// What the model file records of the run that made it.
nlohmann::json run_record(const TrainOptions& options, int shards, double seconds, const Validation& last) {
  return {{"data", options.data_description},
          {"stages", options.stages},
          {"steps", options.steps},
          {"batch", options.batch},
          {"learning_rate_scale", options.learning_rate_scale},
          {"warmup_steps", options.warmup_steps},
          {"weight_loss", options.paper_weight_loss ? "eq. 17" : "eq. 17 + dense support"},
          {"sparse_softmax_support", options.ground_truth_top_k ? "ground truth's top k" : "own top k"},
          {"seed", options.seed},
          {"device", options.device},
          {"world_size", shards},
          {"wall_seconds_last_run", seconds},
          {"validation", validation_json(last)},
          {"revision", SKINPOSE_GIT_REVISION}};
}

}  // namespace

Validation train(const TrainOptions& options, const TrainingData& data) {
  if (options.stages.empty() || options.stages.size() != options.steps.size()) throw InvalidInputError("train: one step count per stage");
  if (data.generators.empty() || !data.validation) throw InvalidInputError("train: no training data");
  if (options.batch < 1) throw InvalidInputError(fmt::format("--batch: expected at least 1, got {}", options.batch));
  const torch::Device device(options.device == "cuda" ? torch::kCUDA : torch::kCPU);
  if (device.is_cuda() && !torch::cuda::is_available()) {
    throw InvalidInputError("--device cuda: this LibTorch build has no CUDA, or no GPU is visible");
  }
  const auto started = std::chrono::steady_clock::now();
  SkinposeModel model = starting_model(options);
  model->to(device);
  DataParallel* const parallel = options.parallel;
  const bool leader = parallel == nullptr || parallel->leader();
  const ValidationSets validation = validation_sets(options, data, leader, device);

  Checkpoint position;
  const std::filesystem::path checkpoint_path = beside(options.out, ".ckpt");
  if (options.resume) {
    if (!std::filesystem::exists(checkpoint_path)) throw IoError(fmt::format("{}: no checkpoint to resume from", checkpoint_path.string()));
    position = load_checkpoint(checkpoint_path, model, nullptr, device);
  }
  // Every rank reads the same files; rank 0's weights win (a random start differs per process).
  if (parallel != nullptr) parallel->broadcast_from_leader(model->parameters());
  std::ofstream log;
  if (leader) {
    // A resumed run repeats the steps after its checkpoint: their lines go first.
    if (options.resume) trim_training_log(beside(options.out, ".log.jsonl"), options.stages, position);
    log.open(beside(options.out, ".log.jsonl"), options.resume ? std::ios::app : std::ios::trunc);
  }
  Run run{options, data, model, validation, device, checkpoint_path, log, started, parallel, leader,
          parallel != nullptr ? parallel->rank() : 0, parallel != nullptr ? parallel->world_size() : 1, {}, 0};
  for (std::size_t index = static_cast<std::size_t>(position.stage_index); index < options.stages.size(); ++index) {
    if (!run_stage(run, index, position)) break;
  }
  if (!leader) return run.last;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  save_model(options.out, model, run_record(options, run.shards, seconds, run.last));
  return run.last;
}

}  // namespace skinpose
