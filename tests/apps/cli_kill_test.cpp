// `kill -9` (issue 14 §4). During training: a small run is killed at random moments, then
// resumed each time; no checkpoint is ever corrupt, at most one checkpoint interval of steps
// is lost, and the logged loss curve equals the uninterrupted run's bit for bit. While a mesh
// is written: the output is the old file or the new one, never part of one.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <random>
#include <thread>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "apps/cli_run.h"
#include "skinpose/io/mesh_io.h"
#include "skinpose/nn/skinpose_model.h"
#include "skinpose/train/checkpoint.h"
#include "support/synthetic_smpl.h"
#include "support/test_meshes.h"
#include "train/training_log.h"

namespace skinpose {
namespace {

constexpr int kSteps = 40;
constexpr int kValidateEvery = 5;
constexpr int kLogEvery = 10;  // TrainOptions::log_every, the CLI's

/// The training command line for `out`, resumed or not.
std::vector<std::string> train_arguments(const std::filesystem::path& smpl, const std::filesystem::path& out, bool resume) {
  std::vector<std::string> arguments = {SKINPOSE_CLI_PATH, "--threads", "1", "train", "--out", out.string(), "--body", "smpl:" + smpl.string(),
                                        "--stage", "1", "--steps", std::to_string(kSteps), "--batch", "2", "--validation-pairs", "2",
                                        "--validate-every", std::to_string(kValidateEvery), "--seed", "3", "--transfer-prior", "source"};
  if (resume) arguments.push_back("--resume");
  return arguments;
}

/// Starts `arguments` as a process of its own, output to `log_file`; returns its pid.
pid_t start(const std::vector<std::string>& arguments, const std::filesystem::path& log_file) {
  const pid_t pid = fork();
  if (pid == 0) {
    const int out = open(log_file.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    dup2(out, STDOUT_FILENO);
    dup2(out, STDERR_FILENO);
    std::vector<char*> argv;
    for (const std::string& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

/// The largest step of the log's readable step lines (0 for none).
long long last_logged_step(const std::filesystem::path& log) {
  long long last = 0;
  std::ifstream in(log);
  for (std::string line; std::getline(in, line);) {
    const nlohmann::json json = nlohmann::json::parse(line, nullptr, false);
    if (!json.is_discarded() && json.contains("step")) last = std::max(last, json["step"].get<long long>());
  }
  return last;
}

TEST(CliKill, KilledAtRandomMomentsAndResumedItMatchesTheUninterruptedRun) {
  test::ScratchDir dir;
  const std::filesystem::path smpl = test::write_synthetic_smpl(dir.path("smpl.npz"));
  const std::filesystem::path straight = dir.path("straight.pt"), killed = dir.path("killed.pt");
  int status = 0;
  waitpid(start(train_arguments(smpl, straight, false), dir.path("straight.txt")), &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << read_file_bytes(dir.path("straight.txt"));
  const std::vector<double> uninterrupted = test::logged_losses(straight.string() + ".log.jsonl");
  ASSERT_EQ(uninterrupted.size(), static_cast<std::size_t>(kSteps / kLogEvery));

  NetworkConfig config = NetworkConfig::standard();
  config.network_vertices = test::kSyntheticSmplVertices;  // the CLI trains at the body's resolution
  std::mt19937 random(7);
  std::uniform_int_distribution<int> delay_ms(900, 2200);  // LibTorch's start-up (~0.8 s), then some of the ~4 s of steps
  const std::filesystem::path checkpoint = killed.string() + ".ckpt", log = killed.string() + ".log.jsonl";
  int kills = 0;
  for (int attempt = 0; attempt < 4; ++attempt) {
    const pid_t pid = start(train_arguments(smpl, killed, std::filesystem::exists(checkpoint)), dir.path("killed.txt"));
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms(random)));
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    if (WIFEXITED(status)) break;  // it finished first: nothing more to kill
    ++kills;
    // Whatever it was doing, the checkpoint on disk is whole and at most one interval behind.
    const long long logged = last_logged_step(log);
    if (std::filesystem::exists(checkpoint)) {
      SkinposeModel model(config);
      Checkpoint position;
      ASSERT_NO_THROW(position = load_checkpoint(checkpoint, model, nullptr, torch::kCPU)) << "kill " << kills;
      const long long done = position.stage_index > 0 ? kSteps : position.step;
      EXPECT_LE(logged - done, kValidateEvery) << "kill " << kills;
    } else {
      EXPECT_LE(logged, kValidateEvery) << "kill " << kills;  // killed before its first checkpoint was in place
    }
    if (std::filesystem::exists(killed.string() + ".best")) EXPECT_NO_THROW(load_model(killed.string() + ".best"));
  }
  EXPECT_GE(kills, 2) << read_file_bytes(dir.path("killed.txt"));
  waitpid(start(train_arguments(smpl, killed, std::filesystem::exists(checkpoint)), dir.path("killed.txt")), &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << read_file_bytes(dir.path("killed.txt"));
  const std::vector<double> resumed = test::logged_losses(log);
  ASSERT_EQ(resumed.size(), uninterrupted.size());
  for (std::size_t i = 0; i < resumed.size(); ++i) EXPECT_DOUBLE_EQ(resumed[i], uninterrupted[i]) << "step " << (i + 1) * kLogEvery;
  EXPECT_NO_THROW(load_model(killed));
}

TEST(CliKill, AMeshBeingWrittenIsTheOldFileOrTheNewOneNeverHalfOfOne) {
  test::ScratchDir dir;
  const Mesh small = test::icosphere(1), big = test::icosphere(7);  // 42 and 163842 vertices
  write_mesh(dir.path("big.obj"), big);
  std::mt19937 random(11);
  std::uniform_int_distribution<int> delay_us(2'000, 120'000);
  int interrupted = 0;
  for (int attempt = 0; attempt < 12; ++attempt) {
    write_mesh(dir.path("out.obj"), small);  // the old file
    const pid_t pid = start({SKINPOSE_CLI_PATH, "convert", dir.path("big.obj").string(), dir.path("out.obj").string()}, dir.path("convert.txt"));
    std::this_thread::sleep_for(std::chrono::microseconds(delay_us(random)));
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    interrupted += WIFSIGNALED(status) ? 1 : 0;
    const int vertices = read_mesh(dir.path("out.obj")).vertex_count();
    EXPECT_TRUE(vertices == small.vertex_count() || vertices == big.vertex_count()) << vertices << " vertices after kill " << attempt;
  }
  EXPECT_GE(interrupted, 3);
}

}  // namespace
}  // namespace skinpose
