#include <netinet/in.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include <ATen/Parallel.h>
#include <gtest/gtest.h>
#include <torch/types.h>

#include "distributed_run.h"
#include "skinpose/nn/skinpose_model.h"
#include "skinpose/util/error.h"
#include "support/synthetic_smpl.h"
#include "support/test_meshes.h"
#include "training_log.h"

extern char** environ;

namespace skinpose {
namespace {

/// A TCP port nobody listens on right now (the kernel's pick).
int free_port() {
  const int socket_fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  address.sin_port = 0;
  socklen_t size = sizeof(address);
  EXPECT_EQ(::bind(socket_fd, reinterpret_cast<sockaddr*>(&address), size), 0);
  EXPECT_EQ(::getsockname(socket_fd, reinterpret_cast<sockaddr*>(&address), &size), 0);
  ::close(socket_fd);
  return ntohs(address.sin_port);
}

/// Starts distributed_training_worker as `run`'s rank; returns its pid.
pid_t start_worker(const test::DistributedRun& run, bool die = false) {
  std::vector<std::string> arguments = {SKINPOSE_DISTRIBUTED_WORKER_PATH, run.smpl.string(), run.out.string(), std::to_string(run.world_size),
                                        std::to_string(run.rank), run.init_method, std::to_string(run.learning_rate_scale),
                                        std::to_string(run.stop_after)};
  if (die) arguments.emplace_back("die");
  std::vector<char*> argv;
  for (std::string& argument : arguments) argv.push_back(argument.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  EXPECT_EQ(::posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ), 0) << argv[0];
  return pid;
}

int exit_code(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

class DistributedTraining : public ::testing::Test {
 protected:
  void SetUp() override { at::set_num_threads(1); }
  test::ScratchDir dir;
  std::filesystem::path smpl = test::write_synthetic_smpl(dir.path("smpl.npz"));

  test::DistributedRun rank(int r, const std::string& init_method) const {
    test::DistributedRun run;
    run.smpl = smpl;
    run.out = dir.path(fmt::format("rank{}.pt", r));
    run.world_size = 2;
    run.rank = r;
    run.init_method = init_method;
    return run;
  }
};

TEST_F(DistributedTraining, TwoProcessesMatchOneProcessWithTheCombinedBatch) {
  test::DistributedRun alone;
  alone.smpl = smpl;
  alone.out = dir.path("alone.pt");
  alone.batch = 4;
  test::train_rank(alone);

  // Every step checks that both ranks hold bit-identical weights (replica_check_every = 1).
  const std::string init = "file://" + dir.path("store").string();
  const pid_t other = start_worker(rank(1, init));
  test::train_rank(rank(0, init));
  ASSERT_EQ(exit_code(other), 0);
  EXPECT_FALSE(std::filesystem::exists(dir.path("rank1.pt"))) << "only rank 0 writes files";
  EXPECT_FALSE(std::filesystem::exists(dir.path("rank1.pt.log.jsonl")));

  const std::vector<double> one = test::logged_losses(dir.path("alone.pt.log.jsonl")), two = test::logged_losses(dir.path("rank0.pt.log.jsonl"));
  ASSERT_EQ(one.size(), 4u);
  ASSERT_EQ(two.size(), 4u);
  for (std::size_t step = 0; step < one.size(); ++step) EXPECT_NEAR(two[step], one[step], 1e-5 * one[step]) << "step " << step + 1;

  const LoadedModel single = load_model(dir.path("alone.pt")), parallel = load_model(dir.path("rank0.pt"));
  const auto expected = single.model->named_parameters();
  double largest = 0;
  for (const auto& item : parallel.model->named_parameters()) {
    largest = std::max(largest, (item.value() - expected[item.key()]).abs().max().item<double>());
  }
  EXPECT_LT(largest, 1e-5) << "largest weight difference after 4 steps";
  // And training moved the weights far more than that.
  const LoadedModel start = [&] {
    test::DistributedRun untrained = alone;
    untrained.out = dir.path("untrained.pt");
    untrained.steps = 1;
    untrained.learning_rate_scale = 1e-3;
    test::train_rank(untrained);
    return load_model(untrained.out);
  }();
  double moved = 0;
  for (const auto& item : start.model->named_parameters()) moved = std::max(moved, (item.value() - expected[item.key()]).abs().max().item<double>());
  EXPECT_GT(moved, 100 * largest);
}

TEST_F(DistributedTraining, ReplicaCheckCatchesRanksStartedWithOtherOptions) {
  const std::string init = "file://" + dir.path("store").string();
  test::DistributedRun faster = rank(1, init);
  faster.learning_rate_scale = 2.0;
  const pid_t other = start_worker(faster);
  try {
    test::train_rank(rank(0, init));
    ADD_FAILURE() << "ranks with other learning rates trained on";
  } catch (const IoError& error) {
    EXPECT_NE(std::string(error.what()).find("the replicas' weights differ after stage 3 step 1"), std::string::npos) << error.what();
  }
  EXPECT_EQ(exit_code(other), 1);
}

TEST_F(DistributedTraining, RankThatDiesFailsTheOtherQuicklyWithOneLine) {
  const std::string init = fmt::format("tcp://127.0.0.1:{}", free_port());
  test::DistributedRun dying = rank(1, init);
  dying.stop_after = 2;
  const pid_t other = start_worker(dying, /*die=*/true);
  const auto started = std::chrono::steady_clock::now();
  try {
    test::train_rank(rank(0, init));  // 60 s timeout: the closed connection must be noticed long before
    ADD_FAILURE() << "rank 0 trained on without its peer";
  } catch (const IoError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("distributed training, rank 0 of 2:"), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(), 30.0);
  EXPECT_EQ(exit_code(other), 0);
}

TEST_F(DistributedTraining, RankThatNeverComesTimesOut) {
  test::DistributedRun lonely = rank(0, fmt::format("tcp://127.0.0.1:{}", free_port()));
  lonely.timeout_seconds = 2;
  const auto started = std::chrono::steady_clock::now();
  try {
    test::train_rank(lonely);
    ADD_FAILURE() << "rank 0 trained without rank 1";
  } catch (const IoError& error) {
    EXPECT_NE(std::string(error.what()).find("cannot meet the other ranks"), std::string::npos) << error.what();
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(), 20.0);
}

TEST(DistributedOptions, ComeFromTheLaunchersEnvironment) {
  ::setenv("WORLD_SIZE", "4", 1);
  ::setenv("RANK", "3", 1);
  ::setenv("MASTER_ADDR", "node7", 1);
  ::setenv("MASTER_PORT", "1234", 1);
  DistributedOptions options = distributed_options_from_environment(-1, -1, "");
  EXPECT_EQ(options.world_size, 4);
  EXPECT_EQ(options.rank, 3);
  EXPECT_EQ(options.init_method, "tcp://node7:1234");
  options = distributed_options_from_environment(2, 1, "file:///tmp/x");  // flags win
  EXPECT_EQ(options.world_size, 2);
  EXPECT_EQ(options.rank, 1);
  EXPECT_EQ(options.init_method, "file:///tmp/x");
  ::unsetenv("WORLD_SIZE");
  ::unsetenv("RANK");
  ::setenv("SLURM_NTASKS", "8", 1);  // srun's names when torchrun's are absent
  ::setenv("SLURM_PROCID", "5", 1);
  options = distributed_options_from_environment(-1, -1, "");
  EXPECT_EQ(options.world_size, 8);
  EXPECT_EQ(options.rank, 5);
  ::setenv("RANK", "two", 1);
  EXPECT_THROW(distributed_options_from_environment(-1, -1, ""), InvalidInputError);
  for (const char* name : {"RANK", "MASTER_ADDR", "MASTER_PORT", "SLURM_NTASKS", "SLURM_PROCID"}) ::unsetenv(name);
  options = distributed_options_from_environment(-1, -1, "");
  EXPECT_EQ(options.world_size, 1);
  EXPECT_FALSE(options.distributed());
}

TEST(DataParallel, RefusesBadRanksAndInitMethods) {
  DistributedOptions options;
  options.world_size = 2;
  options.rank = 2;
  options.init_method = "tcp://127.0.0.1:29500";
  EXPECT_THROW(DataParallel{options}, InvalidInputError);
  options.rank = 0;
  options.init_method = "udp://somewhere";
  EXPECT_THROW(DataParallel{options}, InvalidInputError);
  options.init_method = "tcp://127.0.0.1:99999";
  EXPECT_THROW(DataParallel{options}, InvalidInputError);
}

}  // namespace
}  // namespace skinpose
