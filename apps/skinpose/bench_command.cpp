#include <algorithm>
#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "model_option.h"
#include "skinpose/body/body_model.h"
#include "skinpose/data/pair_generator.h"
#include "skinpose/infer/pose_transfer.h"
#include "skinpose/infer/rig_prediction.h"
#include "skinpose/infer/sequence_transfer.h"
#include "skinpose/io/mesh_io.h"
#include "skinpose/util/thread_count.h"
#include "skinpose/util/error.h"

namespace skinpose::cli {

namespace {

struct Timing {
  std::string what;
  double median_ms = 0;
  double per_second = 0;  ///< items per second, where an item is not one call
  std::string item;
};

/// Median wall time of `repeat` calls (after one warm-up call).
double median_ms(int repeat, const std::function<void()>& work) {
  work();
  std::vector<double> ms;
  for (int i = 0; i < repeat; ++i) {
    const auto start = std::chrono::steady_clock::now();
    work();
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  std::nth_element(ms.begin(), ms.begin() + static_cast<std::ptrdiff_t>(ms.size() / 2), ms.end());
  return ms[ms.size() / 2];
}

/// A regular octahedron 1 m across: the smallest closed mesh, for the start-up row.
Mesh octahedron() {
  Mesh mesh;
  mesh.vertices.resize(6, 3);
  mesh.vertices << 0.5f, 0, 0, -0.5f, 0, 0, 0, 0.5f, 0, 0, -0.5f, 0, 0, 0, 0.5f, 0, 0, -0.5f;
  mesh.triangles.resize(8, 3);
  mesh.triangles << 0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5;
  return mesh;
}

/// `skinpose` (the binary beside this one) run with `arguments` as a whole new process,
/// its output discarded; throws IoError when it fails.
void run_skinpose_process(const std::vector<std::string>& arguments) {
  std::error_code error;
  const std::filesystem::path binary = std::filesystem::read_symlink("/proc/self/exe", error).parent_path() / "skinpose";
  std::vector<std::string> words = {binary.string()};
  words.insert(words.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (std::string& word : words) argv.push_back(word.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t quiet;
  posix_spawn_file_actions_init(&quiet);
  posix_spawn_file_actions_addopen(&quiet, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&quiet, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t child = 0;
  const int spawned = posix_spawn(&child, binary.c_str(), &quiet, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&quiet);
  int status = 0;
  if (spawned != 0 || waitpid(child, &status, 0) != child || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw IoError(fmt::format("bench: `{} {}` failed", binary.string(), fmt::join(arguments, " ")));
  }
}

/// The fit is timed at this many steps (or the default, when that is on).
constexpr int kBenchFitIterations = kDefaultFitIterations > 0 ? kDefaultFitIterations : 10;

}  // namespace

void add_bench_command(CLI::App& app) {
  struct Options {
    std::string model, body = "makehuman", json;
    int repeat = 5;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand("bench", "Time what a user runs: start-up, generation, file reading, rig, transfer, sequences (median wall times)");
  add_model_option(command, options->model);
  command->add_option("--body", options->body, "body model the test meshes come from");
  command->add_option("--repeat", options->repeat, "timed runs per measurement (after one warm-up)")->check(CLI::Range(1, 1000));
  command->add_flag("--json", [options](std::int64_t) { options->json = "-"; }, "print JSON instead of a table");
  command->callback([options] {
    const std::unique_ptr<PoseNetworks> networks = load_inference_model(options->model);
    PoseNetworks& model = *networks;
    const int network_vertices = model.config().network_vertices;
    auto full_body = std::shared_ptr<const BodyModel>(open_body_model(options->body, 0));
    auto network_body = std::shared_ptr<const BodyModel>(open_body_model(options->body, network_vertices));
    const PairGenerator full(full_body), network(network_body);
    const TrainingPair big = full.generate(7, 0), small = network.generate(7, 0);
    const std::filesystem::path scratch = std::filesystem::temp_directory_path() / fmt::format("skinpose-bench-{}", ::getpid());
    std::filesystem::create_directories(scratch);
    write_mesh(scratch / "body.obj", big.source);
    write_mesh(scratch / "reference.obj", big.reference);
    write_mesh(scratch / "octahedron.obj", octahedron());
    write_mesh(scratch / "body.ply", big.source);
    const Motion motion = network.generate_motion(7, 16);
    // Issue 41's bar is a sequence at full resolution (source and frames alike).
    const Motion full_motion = full.generate_motion(7, 16);
    std::vector<std::string> names(motion.frames.size(), "frame");
    SequenceOptions sequence;
    sequence.show_progress = false;

    std::vector<Timing> timings;
    const int r = options->repeat;
    // Whole processes, as a user's script runs them: start-up, reading, work, writing, exit.
    const std::string threads = std::to_string(requested_thread_count());
    timings.push_back({"process: skinpose info, 8 triangles",
                       median_ms(r, [&] { run_skinpose_process({"--threads", threads, "info", (scratch / "octahedron.obj").string()}); }), 0, ""});
    timings.push_back({fmt::format("process: skinpose transfer, {} vertices", big.source.vertex_count()), median_ms(r, [&] {
                         run_skinpose_process({"--threads", threads, "transfer", "--source", (scratch / "body.obj").string(), "--reference",
                                               (scratch / "reference.obj").string(), "-o", (scratch / "posed.obj").string(), "--model", options->model});
                       }), 0, ""});
    timings.push_back({"generate one pair, full resolution", median_ms(r, [&] { (void)full.generate(7, 1); }), 0, ""});
    timings.push_back({fmt::format("read OBJ, {} vertices", big.source.vertex_count()), median_ms(r, [&] { (void)read_mesh(scratch / "body.obj"); }), 0, ""});
    timings.push_back({"read binary PLY, same mesh", median_ms(r, [&] { (void)read_mesh(scratch / "body.ply"); }), 0, ""});
    timings.push_back({fmt::format("rig, {} vertices", small.source.vertex_count()), median_ms(r, [&] { (void)predict_rig(model, small.source, "s"); }), 0, ""});
    timings.push_back({fmt::format("rig, {} vertices", big.source.vertex_count()), median_ms(r, [&] { (void)predict_rig(model, big.source, "s"); }), 0, ""});
    timings.push_back({fmt::format("transfer, {} vertices each", small.source.vertex_count()),
                       median_ms(r, [&] { (void)transfer_pose(model, small.source, small.reference); }), 0, ""});
    timings.push_back({fmt::format("transfer, {} vertices each", big.source.vertex_count()),
                       median_ms(r, [&] { (void)transfer_pose(model, big.source, big.reference); }), 0, ""});
    PoseTransferOptions fitted;
    fitted.fit.iterations = kBenchFitIterations;
    timings.push_back({fmt::format("transfer + {} fit steps, {} vertices each", fitted.fit.iterations, big.source.vertex_count()),
                       median_ms(r, [&] { (void)transfer_pose(model, big.source, big.reference, fitted); }), 0, ""});
    const double sequence_ms = median_ms(r, [&] { (void)transfer_sequence(model, motion.source, motion.frames, names, sequence); });
    timings.push_back({fmt::format("sequence of {} frames, batch {}", motion.frames.size(), sequence.batch), sequence_ms,
                       1000.0 * static_cast<double>(motion.frames.size()) / sequence_ms, "frames"});
    const double full_sequence_ms = median_ms(r, [&] { (void)transfer_sequence(model, full_motion.source, full_motion.frames, names, sequence); });
    timings.push_back({fmt::format("sequence of {} frames, {} vertices, batch {}", full_motion.frames.size(), full_motion.source.vertex_count(), sequence.batch),
                       full_sequence_ms, 1000.0 * static_cast<double>(full_motion.frames.size()) / full_sequence_ms, "frames"});
    std::filesystem::remove_all(scratch);

    if (!options->json.empty()) {
      nlohmann::json rows = nlohmann::json::array();
      for (const Timing& t : timings) {
        nlohmann::json row = {{"what", t.what}, {"median_ms", t.median_ms}};
        if (t.per_second > 0) row[t.item + "_per_second"] = t.per_second;
        rows.push_back(row);
      }
      fmt::print("{}\n", nlohmann::json({{"threads", requested_thread_count()}, {"repeat", r}, {"rows", rows}}).dump(1));
      return;
    }
    fmt::print("{} threads, median of {} runs\n", requested_thread_count(), r);
    for (const Timing& t : timings) {
      const std::string rate = t.per_second > 0 ? fmt::format("  ({:.1f} {}/s)", t.per_second, t.item) : "";
      fmt::print("{:<44} {:>10.1f} ms{}\n", t.what, t.median_ms, rate);
    }
  });
}

}  // namespace skinpose::cli
