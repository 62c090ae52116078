#include "skinpose/train/data_parallel.h"

#include <cstdlib>
#include <functional>
#include <limits>

#include <fmt/format.h>
#include <torch/version.h>
#include <torch/csrc/distributed/c10d/FileStore.hpp>
#include <torch/csrc/distributed/c10d/TCPStore.hpp>
#ifdef SKINPOSE_WITH_GLOO
#include <torch/csrc/distributed/c10d/ProcessGroupGloo.hpp>
#endif
#ifdef SKINPOSE_WITH_NCCL
#include <torch/csrc/distributed/c10d/ProcessGroupNCCL.hpp>
#endif

#include "skinpose/nn/tensor_fingerprint.h"
#include "skinpose/util/error.h"

namespace skinpose {

namespace {

// LibTorch 1.13's process groups are c10d::ProcessGroup; from 2.0 on they are backends of
// one (c10d::Backend), with the same collectives.
#if TORCH_VERSION_MAJOR >= 2
using Collectives = c10d::Backend;
#else
using Collectives = c10d::ProcessGroup;
#endif

/// The first line of an exception's message: c10d's carry a source location and sometimes
/// a backtrace after it.
std::string first_line(const std::exception& error) {
  const auto* c10_error = dynamic_cast<const c10::Error*>(&error);
  std::string text = c10_error != nullptr ? c10_error->what_without_backtrace() : error.what();
  if (const std::size_t end = text.find('\n'); end != std::string::npos) text.resize(end);
  return text;
}

int environment_integer(const char* name, int fallback) {
  const char* text = std::getenv(name);
  if (text == nullptr || *text == '\0') return fallback;
  char* end = nullptr;
  const long value = std::strtol(text, &end, 10);
  if (*end != '\0' || value < 0 || value > std::numeric_limits<int>::max()) {
    throw InvalidInputError(fmt::format("environment variable {}={}: expected a non-negative integer", name, text));
  }
  return static_cast<int>(value);
}

struct Endpoint {
  std::string host;
  std::uint16_t port = 0;
};

Endpoint parse_tcp(const std::string& init_method) {
  const std::string rest = init_method.substr(6);  // after "tcp://"
  const std::size_t colon = rest.rfind(':');
  if (colon == std::string::npos || colon == 0) throw InvalidInputError(fmt::format("--dist-init {}: expected tcp://HOST:PORT", init_method));
  const std::string port = rest.substr(colon + 1);
  char* end = nullptr;
  const long number = std::strtol(port.c_str(), &end, 10);
  if (port.empty() || *end != '\0' || number < 1 || number > 65535) {
    throw InvalidInputError(fmt::format("--dist-init {}: port {} is not in 1-65535", init_method, port));
  }
  std::string host = rest.substr(0, colon);
  if (host.size() > 2 && host.front() == '[' && host.back() == ']') host = host.substr(1, host.size() - 2);  // [::1]
  return {host, static_cast<std::uint16_t>(number)};
}

/// Tensors cut into flat buckets of one dtype and device, at most kBucketBytes each.
constexpr std::int64_t kBucketBytes = 16 << 20;

std::vector<std::vector<torch::Tensor>> buckets_of(const std::vector<torch::Tensor>& tensors) {
  std::vector<std::vector<torch::Tensor>> buckets;
  std::int64_t bytes = 0;
  for (const torch::Tensor& tensor : tensors) {
    const bool fits = !buckets.empty() && buckets.back().front().scalar_type() == tensor.scalar_type() &&
                      buckets.back().front().device() == tensor.device() && bytes + tensor.nbytes() <= kBucketBytes;
    if (!fits) {
      buckets.emplace_back();
      bytes = 0;
    }
    buckets.back().push_back(tensor);
    bytes += static_cast<std::int64_t>(tensor.nbytes());
  }
  return buckets;
}

torch::Tensor flatten(const std::vector<torch::Tensor>& tensors) {
  std::vector<torch::Tensor> flat;
  flat.reserve(tensors.size());
  for (const torch::Tensor& tensor : tensors) flat.push_back(tensor.reshape({-1}));
  return torch::cat(flat);
}

void unflatten_into(const torch::Tensor& flat, const std::vector<torch::Tensor>& tensors) {
  std::int64_t offset = 0;
  for (const torch::Tensor& tensor : tensors) {
    tensor.view({-1}).copy_(flat.narrow(0, offset, tensor.numel()));
    offset += tensor.numel();
  }
}

}  // namespace

DistributedOptions distributed_options_from_environment(int world_size, int rank, const std::string& init_method) {
  DistributedOptions options;
  options.world_size = world_size >= 0 ? world_size : environment_integer("WORLD_SIZE", environment_integer("SLURM_NTASKS", 1));
  options.rank = rank >= 0 ? rank : environment_integer("RANK", environment_integer("SLURM_PROCID", 0));
  options.init_method = init_method;
  if (options.init_method.empty()) {
    const char* address = std::getenv("MASTER_ADDR");
    if (address != nullptr && *address != '\0') {
      options.init_method = fmt::format("tcp://{}:{}", address, environment_integer("MASTER_PORT", 29500));
    }
  }
  return options;
}

struct DataParallel::Group {
  c10::intrusive_ptr<c10d::Store> store;
  c10::intrusive_ptr<Collectives> processes;
  bool host_copies = false;  ///< Gloo with CUDA tensors: reduce on the host

  /// Runs one collective and waits for it; c10d's errors become one line naming `what`.
  void run(const DataParallel& self, const std::string& what, const std::function<c10::intrusive_ptr<c10d::Work>()>& collective) const {
    try {
      collective()->wait();
    } catch (const std::exception& error) {
      throw IoError(fmt::format("distributed training, rank {} of {}: {} failed (a rank died, hung or was started with other options?): {}",
                                self.rank(), self.world_size(), what, first_line(error)));
    }
  }
};

DataParallel::DataParallel(const DistributedOptions& options) : options_(options), group_(std::make_unique<Group>()) {
  if (options.world_size < 1) throw InvalidInputError(fmt::format("--world-size: expected at least 1, got {}", options.world_size));
  if (options.rank < 0 || options.rank >= options.world_size) {
    throw InvalidInputError(fmt::format("--rank: {} is not in 0-{} (world size {})", options.rank, options.world_size - 1, options.world_size));
  }
  if (options.init_method.rfind("tcp://", 0) != 0 && options.init_method.rfind("file://", 0) != 0) {
    throw InvalidInputError(fmt::format("--dist-init '{}': expected tcp://HOST:PORT or file://PATH (or MASTER_ADDR and MASTER_PORT)",
                                        options.init_method));
  }
  const auto timeout = std::chrono::duration_cast<std::chrono::milliseconds>(options.timeout);
  try {
    if (options.init_method.rfind("tcp://", 0) == 0) {
      const Endpoint endpoint = parse_tcp(options.init_method);
      c10d::TCPStoreOptions store_options;
      store_options.port = endpoint.port;
      store_options.isServer = options.rank == 0;
      store_options.numWorkers = static_cast<std::size_t>(options.world_size);
      store_options.waitWorkers = true;
      store_options.timeout = timeout;
      group_->store = c10::make_intrusive<c10d::TCPStore>(endpoint.host, store_options);
    } else {
      group_->store = c10::make_intrusive<c10d::FileStore>(options.init_method.substr(7), options.world_size);
      group_->store->setTimeout(timeout);
    }
#ifdef SKINPOSE_WITH_NCCL
    if (options.device == "cuda") {
      auto nccl = c10d::ProcessGroupNCCL::Options::create();
      nccl->timeout = timeout;
      group_->processes = c10::make_intrusive<c10d::ProcessGroupNCCL>(group_->store, options.rank, options.world_size, nccl);
      backend_ = "nccl";
    }
#endif
#ifdef SKINPOSE_WITH_GLOO
    if (!group_->processes) {
      auto gloo = c10d::ProcessGroupGloo::Options::create(timeout);
      // As PyTorch does: GLOO_SOCKET_IFNAME picks the network interface, else this host's address.
      const char* interface = std::getenv("GLOO_SOCKET_IFNAME");
      gloo->devices.push_back(interface != nullptr && *interface != '\0' ? c10d::ProcessGroupGloo::createDeviceForInterface(interface)
                                                                          : c10d::ProcessGroupGloo::createDefaultDevice());
      group_->processes = c10::make_intrusive<c10d::ProcessGroupGloo>(group_->store, options.rank, options.world_size, gloo);
      group_->host_copies = options.device == "cuda";
      backend_ = "gloo";
    }
#endif
    if (!group_->processes) throw InvalidInputError("--world-size: this build has no distributed backend (Debian: install libgloo-dev and rebuild)");
  } catch (const Error&) {
    throw;
  } catch (const std::exception& error) {
    throw IoError(fmt::format("distributed training, rank {} of {}: cannot meet the other ranks at {} within {} s: {}", options.rank,
                              options.world_size, options.init_method, options.timeout.count(), first_line(error)));
  }
}

DataParallel::~DataParallel() = default;

void DataParallel::broadcast_from_leader(const std::vector<torch::Tensor>& tensors) {
  const torch::NoGradGuard no_grad;
  for (const std::vector<torch::Tensor>& bucket : buckets_of(tensors)) {
    std::vector<torch::Tensor> flat = {flatten(bucket)};
    if (group_->host_copies) flat[0] = flat[0].cpu();
    group_->run(*this, "broadcast of the initial weights", [&] { return group_->processes->broadcast(flat, c10d::BroadcastOptions{}); });
    unflatten_into(flat[0].to(bucket.front().device()), bucket);
  }
}

void DataParallel::average_gradients(const std::vector<torch::Tensor>& parameters) {
  const torch::NoGradGuard no_grad;
  std::vector<torch::Tensor> gradients;
  for (const torch::Tensor& parameter : parameters) {
    if (parameter.grad().defined()) gradients.push_back(parameter.grad());
  }
  const std::vector<std::vector<torch::Tensor>> buckets = buckets_of(gradients);
  std::vector<std::vector<torch::Tensor>> flats;
  std::vector<c10::intrusive_ptr<c10d::Work>> works;
  for (const std::vector<torch::Tensor>& bucket : buckets) {
    flats.push_back({flatten(bucket)});
    if (group_->host_copies) flats.back()[0] = flats.back()[0].cpu();
  }
  try {
    // Every bucket in flight at once; the backend pipelines them.
    for (std::vector<torch::Tensor>& flat : flats) works.push_back(group_->processes->allreduce(flat));
  } catch (const std::exception& error) {
    throw IoError(fmt::format("distributed training, rank {} of {}: gradient all-reduce failed: {}", rank(), world_size(), first_line(error)));
  }
  for (std::size_t b = 0; b < buckets.size(); ++b) {
    group_->run(*this, "gradient all-reduce", [&] { return works[b]; });
    unflatten_into(flats[b][0].div_(world_size()).to(buckets[b].front().device()), buckets[b]);
  }
}

std::vector<double> DataParallel::average(const std::vector<double>& values) {
  std::vector<torch::Tensor> sum = {torch::tensor(values, torch::kDouble)};
  group_->run(*this, "loss all-reduce", [&] { return group_->processes->allreduce(sum); });
  sum[0].div_(world_size());
  return {sum[0].data_ptr<double>(), sum[0].data_ptr<double>() + sum[0].numel()};
}

void DataParallel::check_replicas(const std::vector<torch::Tensor>& tensors, const std::string& when) {
  const auto hash = static_cast<std::int64_t>(tensor_fingerprint(tensors));
  std::vector<torch::Tensor> lowest = {torch::tensor({hash}, torch::kLong)}, highest = {torch::tensor({hash}, torch::kLong)};
  c10d::AllreduceOptions min_options, max_options;
  min_options.reduceOp = c10d::ReduceOp::MIN;
  max_options.reduceOp = c10d::ReduceOp::MAX;
  group_->run(*this, "replica check", [&] { return group_->processes->allreduce(lowest, min_options); });
  group_->run(*this, "replica check", [&] { return group_->processes->allreduce(highest, max_options); });
  if (lowest[0].item<std::int64_t>() != highest[0].item<std::int64_t>()) {
    throw IoError(fmt::format("distributed training, rank {} of {}: the replicas' weights differ {} (were the ranks started with other options?)",
                              rank(), world_size(), when));
  }
}

}  // namespace skinpose
