#pragma once
/// \file data_parallel.h
/// Data-parallel training over PyTorch's own distributed layer (c10d; docs/design.md §11): every
/// rank holds a full replica, draws its own shard of the pairs, and after each backward pass
/// the gradients are summed over the ranks and averaged, so every replica takes the same
/// optimizer step. Gloo on CPUs (what Debian's LibTorch ships), NCCL where built against a
/// CUDA LibTorch and training on a GPU. c10d's headers stay inside data_parallel.cpp.

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <torch/types.h>

namespace skinpose {

/// Where and how the ranks of one run meet.
struct DistributedOptions {
  int world_size = 1;
  int rank = 0;
  /// tcp://HOST:PORT (rank 0 serves the store there) or file://PATH (a file every rank can
  /// reach, e.g. on a shared file system). Unused when world_size is 1.
  std::string init_method;
  /// Bounds the rendezvous and every collective, so a rank that never comes, or hangs,
  /// becomes an error on the others instead of a hang. Covers rank 0's validation, which
  /// the other ranks wait through.
  std::chrono::seconds timeout{600};
  std::string device = "cpu";  ///< "cuda": NCCL where this build has it

  bool distributed() const { return world_size > 1; }
};

/// The launcher conventions, for the fields the command line left unset: WORLD_SIZE and RANK
/// (torchrun), else SLURM_NTASKS and SLURM_PROCID (srun); MASTER_ADDR and MASTER_PORT give
/// tcp://MASTER_ADDR:MASTER_PORT. Throws InvalidInputError for values that are not numbers.
/// `world_size`/`rank` < 0 and an empty `init_method` mean "unset".
DistributedOptions distributed_options_from_environment(int world_size, int rank, const std::string& init_method);

/// One process's membership of a data-parallel run. Errors of the distributed layer (a rank
/// that died, a timeout, an address in use) become one-line skinpose::IoError messages.
class DataParallel {
 public:
  /// Meets the other ranks; throws InvalidInputError for a bad rank, world size or init
  /// method, IoError when the rendezvous fails or times out.
  explicit DataParallel(const DistributedOptions& options);
  ~DataParallel();
  DataParallel(const DataParallel&) = delete;
  DataParallel& operator=(const DataParallel&) = delete;

  int rank() const { return options_.rank; }
  int world_size() const { return options_.world_size; }
  /// Rank 0 alone validates, logs and writes files.
  bool leader() const { return options_.rank == 0; }
  /// "gloo" or "nccl".
  const std::string& backend() const { return backend_; }

  /// Overwrites every rank's tensors with rank 0's (the initial weights).
  void broadcast_from_leader(const std::vector<torch::Tensor>& tensors);
  /// Replaces each parameter's gradient by its mean over the ranks. Gradients travel in flat
  /// buckets of up to 16 MB, all in flight at once (far fewer messages than one per
  /// tensor). Parameters without a gradient are skipped: they are the same on every rank.
  void average_gradients(const std::vector<torch::Tensor>& parameters);
  /// The mean over the ranks of each value (losses for the log).
  std::vector<double> average(const std::vector<double>& values);
  /// Throws IoError naming `when` unless every rank holds bit-identical tensors (compared
  /// through a 64-bit hash of their bytes).
  void check_replicas(const std::vector<torch::Tensor>& tensors, const std::string& when);

 private:
  struct Group;
  DistributedOptions options_;
  std::string backend_;
  std::unique_ptr<Group> group_;
};

}  // namespace skinpose
