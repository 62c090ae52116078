#pragma once
/// \file distributed_run.h
/// One rank of a tiny data-parallel training run, as the distributed tests start it: in the
/// test process itself (rank 0) or in `distributed_training_worker` (the other ranks), both
/// through these options, so that every rank trains the same config.

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "skinpose/body/smpl_body.h"
#include "skinpose/train/data_parallel.h"
#include "skinpose/train/trainer.h"
#include "support/tiny_network.h"

namespace skinpose::test {

struct DistributedRun {
  std::filesystem::path smpl;  ///< a synthetic SMPL file (support/synthetic_smpl.h)
  std::filesystem::path out;
  int world_size = 1;
  int rank = 0;
  std::string init_method;
  int batch = 2;                  ///< per rank
  long long steps = 4;
  double learning_rate_scale = 1.0;
  long long stop_after = -1;
  int timeout_seconds = 60;
};

/// Stage 3 (both networks train) of the tiny network, with a replica check after every step.
inline TrainOptions distributed_train_options(const DistributedRun& run) {
  TrainOptions options;
  options.out = run.out;
  options.stages = {3};
  options.steps = {run.steps};
  options.batch = run.batch;
  options.seed = 7;
  options.validation_pairs = 2;
  options.validate_every = 100;
  options.log_every = 1;
  options.show_progress = false;
  options.learning_rate_scale = run.learning_rate_scale;
  options.stop_after = run.stop_after;
  options.replica_check_every = 1;
  options.network = tiny_network();
  return options;
}

/// Trains one rank (one process alone when world_size is 1) from the same initial weights.
inline Validation train_rank(const DistributedRun& run) {
  torch::manual_seed(3);
  auto generator = std::make_shared<const PairGenerator>(std::make_shared<SmplBody>(run.smpl));
  TrainOptions options = distributed_train_options(run);
  std::unique_ptr<DataParallel> parallel;
  if (run.world_size > 1) {
    DistributedOptions distributed;
    distributed.world_size = run.world_size;
    distributed.rank = run.rank;
    distributed.init_method = run.init_method;
    distributed.timeout = std::chrono::seconds(run.timeout_seconds);
    parallel = std::make_unique<DataParallel>(distributed);
  }
  options.parallel = parallel.get();
  return train(options, {{generator}, generator, nullptr, {}, 0.0});
}

}  // namespace skinpose::test
