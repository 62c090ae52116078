// Runs the real `skinpose` executable, as scripts outside the project do.
#include <sstream>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "apps/cli_run.h"
#include "skinpose/forward/model_file.h"
#include "skinpose/io/animation.h"
#include "skinpose/io/mesh_io.h"
#include "skinpose/io/ply_io.h"
#include "skinpose/util/read_file.h"
#include "skinpose/version.h"
#include "support/hand_written_gltf.h"
#include "support/synthetic_smpl.h"
#include "support/test_meshes.h"

namespace skinpose {
namespace {

class CliInfo : public ::testing::TestWithParam<const char*> {};

TEST_P(CliInfo, ReportsCountsAsJson) {
  test::ScratchDir dir;
  const auto path = dir.path(GetParam());
  write_mesh(path, test::icosphere(2));
  const CliRun run = run_cli(dir, fmt::format("--threads 1 info '{}' --json", path.string()));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json json = nlohmann::json::parse(run.out);
  EXPECT_EQ(json["vertices"], 162);
  EXPECT_EQ(json["triangles"], 320);
  EXPECT_EQ(json["edges"], 480);
  EXPECT_EQ(json["closed"], true);
  EXPECT_EQ(json["components"], 1);
}

INSTANTIATE_TEST_SUITE_P(Formats, CliInfo, ::testing::Values("s.obj", "s.ply", "s.off", "s.glb"));

TEST(Cli, InfoTextShowsSkin) {
  test::ScratchDir dir;
  Mesh mesh = test::cube();
  mesh.skin = test::chain_skin(8, 2);
  write_mesh(dir.path("rig.glb"), mesh);
  const CliRun run = run_cli(dir, fmt::format("info '{}'", dir.path("rig.glb").string()));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("skin          2 joints"), std::string::npos) << run.out;
}

TEST(Cli, InfoSaysInOneLineWhichWayABodyStandsAndWhy) {
  test::ScratchDir dir;
  Mesh body = test::ellipsoid_body();  // +Y up, facing +Z: turned to +Z up, facing −Y
  for (Eigen::Index v = 0; v < body.vertices.rows(); ++v) body.vertices.row(v) = Eigen::RowVector3f(body.vertices(v, 0), -body.vertices(v, 2), body.vertices(v, 1));
  write_mesh(dir.path("z_up.obj"), body);
  const CliRun run = run_cli(dir, fmt::format("info '{}'", dir.path("z_up.obj").string()));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("frame         up +z, front -y (from the shape"), std::string::npos) << run.out;
  const CliRun told = run_cli(dir, fmt::format("info '{}' --up y --front z", dir.path("z_up.obj").string()));
  ASSERT_EQ(told.exit_code, 0) << told.err;
  EXPECT_NE(told.out.find("frame         up +y, front +z"), std::string::npos) << told.out;
}

TEST(Cli, EveryBadInputIsOneLineError) {
  test::ScratchDir dir;
  write_ply(dir.path("full.ply"), test::icosphere(1));
  std::string truncated = read_file_bytes(dir.path("full.ply"));
  truncated.resize(truncated.size() - 20);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {dir.path("missing.obj").string(), "no such file"},
      {dir.write("mesh.xyz", "1 2 3\n").string(), "unknown mesh format"},
      {dir.write("cut.ply", truncated).string(), "truncated"},
      {dir.write("empty.obj", "# no vertices\n").string(), "mesh has no vertices"},
      {dir.write("range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n").string(), "out of range"},
      {dir.write("nan.off", "OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n").string(), "non-finite"},
      {dir.write("huge.ply", "ply\nformat ascii 1.0\nelement vertex 9000000\nproperty float x\nproperty float y\nproperty float z\nend_header\n").string(),
       "more than the limit"},
      {dir.write("junk.glb", "glTF not really").string(), "not a readable glTF file"},
  };
  for (const auto& [file, problem] : cases) {
    SCOPED_TRACE(file);
    const CliRun run = run_cli(dir, fmt::format("info '{}'", file));
    expect_one_line_error(run, file);
    EXPECT_NE(run.err.find(problem), std::string::npos) << run.err;
  }
}

TEST(Cli, SkinposeNeverLoadsLibTorchNotEvenForRigOrTransfer) {
  // What the dynamic loader maps for `skinpose`, which runs inference: LibTorch's libraries
  // must not be among them.
  test::ScratchDir dir;
  const std::string command = fmt::format("LD_TRACE_LOADED_OBJECTS=1 '{}' > '{}'", SKINPOSE_CLI_PATH, dir.path("libraries").string());
  ASSERT_EQ(std::system(command.c_str()), 0);
  const std::string libraries = read_file_bytes(dir.path("libraries"));
  EXPECT_NE(libraries.find("libc.so"), std::string::npos) << libraries;
  EXPECT_EQ(libraries.find("libtorch"), std::string::npos) << libraries;
  EXPECT_EQ(libraries.find("libc10"), std::string::npos) << libraries;
}

TEST(Cli, LibTorchCommandsAreHandedOverWithTheirOwnHelp) {
  test::ScratchDir dir;
  const CliRun all = run_cli(dir, "--help");
  EXPECT_EQ(all.exit_code, 0);
  for (const char* command : {"info", "convert", "generate", "render", "plot", "rig", "transfer", "eval", "bench", "train", "serve", "upgrade-model"}) {
    EXPECT_NE(all.out.find(command), std::string::npos) << command << " missing from\n" << all.out;
  }
  const CliRun train = run_cli(dir, "--threads 1 train --help");  // answered by skinpose-networks
  EXPECT_EQ(train.exit_code, 0) << train.err;
  EXPECT_NE(train.out.find("--stage"), std::string::npos) << train.out;
  expect_one_line_error(run_cli(dir, "upgrade-model"), "model");
  const CliRun transfer = run_cli(dir, "--threads 1 transfer --help");
  EXPECT_EQ(transfer.exit_code, 0) << transfer.err;
  EXPECT_NE(transfer.out.find("--reference"), std::string::npos) << transfer.out;
  expect_one_line_error(run_cli(dir, "transfer --source"), "--source");
}

TEST(Cli, VersionSaysTheVersionAndWhichModelAndPageItFound) {
  test::ScratchDir dir;
  const CliRun run = run_cli(dir, "--version");
  EXPECT_EQ(run.exit_code, 0) << run.err;
  // The build tree has no share/skinpose: the source tree's model, the page beside the binary.
  EXPECT_EQ(run.out, fmt::format("skinpose {}\nmodel: {}/models/skinpose.pt\npage: {}/web/index.html\n", kVersion, SKINPOSE_SOURCE_DIR,
                                 std::filesystem::path(SKINPOSE_CLI_PATH).parent_path().string()));
  // skinpose-networks, beside it, says the same.
  const std::filesystem::path networks = std::filesystem::path(SKINPOSE_CLI_PATH).parent_path() / "skinpose-networks";
  const std::string command = fmt::format("'{}' --version > '{}'", networks.string(), dir.path("networks.txt").string());
  ASSERT_EQ(std::system(command.c_str()), 0);
  EXPECT_EQ(read_file_bytes(dir.path("networks.txt")), run.out);
}

TEST(Cli, TransferEvalAndServeTakeTheSameTransferSettings) {
  test::ScratchDir dir;
  for (const char* command : {"transfer", "eval", "serve"}) {
    const CliRun help = run_cli(dir, fmt::format("--threads 1 {} --help", command));
    ASSERT_EQ(help.exit_code, 0) << command << ": " << help.err;
    for (const char* flag : {"--residual-smoothing", "--weight-diffusion", "--no-tear-repair", "--fit-iterations", "--no-fit-rolls", "--no-fit-turns", "--no-fit-from-rest",
                             "--fit-reading-margin", "--fit-reading-accept", "--fit-settled", "--fit-prior", "--fit-bones", "--fit-robust-scale", "--fit-wide-scale", "--fit-accept", "--fit-abandon"}) {
      EXPECT_NE(help.out.find(flag), std::string::npos) << command << " lacks " << flag;
    }
  }
  // Checked together after parsing, the same for each command.
  expect_one_line_error(run_cli(dir, "--threads 1 serve --port 0 --fit-accept 0.2 --fit-abandon 0.1"), "--fit-abandon 0.1 is below --fit-accept 0.2");
}

TEST(Cli, ConvertRewritesAMeshInAnotherFormat) {
  test::ScratchDir dir;
  write_mesh(dir.path("in.obj"), test::icosphere(2));
  const CliRun run = run_cli(dir, fmt::format("convert '{}' '{}'", dir.path("in.obj").string(), dir.path("out.ply").string()));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const Mesh original = read_mesh(dir.path("in.obj")), converted = read_mesh(dir.path("out.ply"));
  EXPECT_EQ(converted.vertex_count(), original.vertex_count());
  EXPECT_TRUE(converted.triangles == original.triangles);
  EXPECT_LT((converted.vertices - original.vertices).cwiseAbs().maxCoeff(), 1e-6f);
  expect_one_line_error(run_cli(dir, fmt::format("convert '{}' '{}'", dir.path("in.obj").string(), dir.path("out.xyz").string())), "out.xyz");
}

// The arm's "bend" turns its elbow 90° over 1 s: --time writes the frame playback gives at
// that time, and a time past the end, or a file without animation, is a one-line error.
TEST(Cli, ConvertWritesTheFrameOfAnAnimationAtATime) {
  test::ScratchDir dir;
  const auto arm = dir.write("arm.gltf", test::HandWrittenSkin().json(/*animated=*/true));
  const AnimationFrames played = sample_animation(arm, 4);  // 0, 0.25, …, 1 s
  ASSERT_EQ(played.frames.size(), 5u);
  for (const auto& [time, frame] : {std::pair{"0.75", 3}, std::pair{"0", 0}, std::pair{"1", 4}}) {
    const CliRun run = run_cli(dir, fmt::format("convert '{}' '{}' --time {}", arm.string(), dir.path("frame.obj").string(), time));
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const Mesh written = read_mesh(dir.path("frame.obj"));
    EXPECT_LT((written.vertices - played.frames[static_cast<std::size_t>(frame)].vertices).cwiseAbs().maxCoeff(), 1e-5f) << "at " << time << " s";
  }
  EXPECT_GT((read_mesh(dir.path("frame.obj")).vertices - read_mesh(arm).vertices).cwiseAbs().maxCoeff(), 0.5f);  // the elbow has turned
  expect_one_line_error(run_cli(dir, fmt::format("convert '{}' '{}' --time 1.5", arm.string(), dir.path("late.obj").string())), "past the end");
  EXPECT_FALSE(std::filesystem::exists(dir.path("late.obj")));
  write_mesh(dir.path("still.obj"), test::cube());
  expect_one_line_error(run_cli(dir, fmt::format("convert '{}' '{}' --time 0", dir.path("still.obj").string(), dir.path("out.obj").string())), "still.obj");
  expect_one_line_error(run_cli(dir, fmt::format("convert '{}' '{}' --animation 1", arm.string(), dir.path("out.obj").string())), "--time");
}

TEST(Cli, BadArgumentsAreOneLineErrors) {
  test::ScratchDir dir;
  const auto mesh = dir.path("ok.obj");
  write_mesh(mesh, test::cube());
  expect_one_line_error(run_cli(dir, fmt::format("--threads 0 info '{}'", mesh.string())), "--threads");
  expect_one_line_error(run_cli(dir, "info"), "mesh");
  expect_one_line_error(run_cli(dir, "frobnicate"), "frobnicate");
  // The library says the axes clash; the command line names the flags that mend it.
  expect_one_line_error(run_cli(dir, fmt::format("info '{}' --up y --front -y", mesh.string())), "--up and --front must be different axes");
}

TEST(Cli, GenerateWithTheSameSeedWritesIdenticalFilesAndRenderDrawsThem) {
  test::ScratchDir dir;
  const auto smpl = test::write_synthetic_smpl(dir.path("smpl.npz"));
  for (const char* out : {"a", "b"}) {
    const CliRun run = run_cli(dir, fmt::format("--threads {} generate --out '{}' --pairs 3 --seed 5 --body 'smpl:{}' --full-resolution",
                                                out[0] == 'a' ? 1 : 2, dir.path(out).string(), smpl.string()));
    ASSERT_EQ(run.exit_code, 0) << run.err;
  }
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir.path("a"))) {
    ++files;
    EXPECT_EQ(read_file_bytes(entry.path()), read_file_bytes(dir.path("b") / entry.path().filename())) << entry.path();
  }
  EXPECT_EQ(files, 3 * 5 + 1);
  const CliRun render = run_cli(dir, fmt::format("render '{0}/00000_source.obj' '{0}/00000_target.obj' --rig '{0}/00000_source.rig.json' -o '{1}'",
                                                 dir.path("a").string(), dir.path("pair.png").string()));
  ASSERT_EQ(render.exit_code, 0) << render.err;
  EXPECT_EQ(read_file_bytes(dir.path("pair.png")).substr(1, 3), "PNG");
}

TEST(Cli, PlotDrawsTrainingLogsAndNamesWhatIsMissing) {
  test::ScratchDir dir;
  std::string log;
  for (int step = 10; step <= 200; step += 10) log += fmt::format("{{\"stage\": 1, \"step\": {}, \"loss\": {}, \"weights\": {}}}\n", step, 1.0 / step, 2.0 / step);
  log += "{\"stage\": 1, \"step\": 200, \"validation\": true, \"native\": {\"joint_error_mm\": 80.5}}\n";
  dir.write("a.log.jsonl", log);
  dir.write("b.log.jsonl", log);
  const CliRun run = run_cli(dir, fmt::format("plot '{0}/a.log.jsonl' '{0}/b.log.jsonl' --key weights --smooth 3 -o '{0}/curve.png'", dir.path("").string()));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(read_file_bytes(dir.path("curve.png")).substr(1, 3), "PNG");
  const CliRun validation = run_cli(dir, fmt::format("plot '{0}/a.log.jsonl' --validation --key native.joint_error_mm -o '{0}/v.png'", dir.path("").string()));
  EXPECT_EQ(validation.exit_code, 0) << validation.err;
  expect_one_line_error(run_cli(dir, fmt::format("plot '{0}/a.log.jsonl' --key edges -o '{0}/x.png'", dir.path("").string())), "'edges'");
  dir.write("broken.log.jsonl", "{\"stage\": 1, \"step\"\n");
  expect_one_line_error(run_cli(dir, fmt::format("plot '{0}/broken.log.jsonl' -o '{0}/x.png'", dir.path("").string())), "broken.log.jsonl:1");
  expect_one_line_error(run_cli(dir, fmt::format("plot '{0}/none.log.jsonl' -o '{0}/x.png'", dir.path("").string())), "none.log.jsonl");
  EXPECT_FALSE(std::filesystem::exists(dir.path("x.png")));
}

TEST(Cli, TrainWritesModelCheckpointAndLog) {
  test::ScratchDir dir;
  const auto smpl = test::write_synthetic_smpl(dir.path("smpl.npz"));
  const CliRun run = run_cli(dir, fmt::format("--threads 1 train --out '{}' --body 'smpl:{}' --stage 1 --steps 2 --batch 1 "
                                              "--validation-pairs 1 --validate-every 1",
                                              dir.path("m.pt").string(), smpl.string()));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("validation PMD"), std::string::npos) << run.out;
  for (const char* file : {"m.pt", "m.pt.ckpt", "m.pt.best", "m.pt.log.jsonl"}) EXPECT_TRUE(std::filesystem::exists(dir.path(file))) << file;
  expect_one_line_error(run_cli(dir, fmt::format("train --out '{}' --body 'smpl:{}' --device cuda --steps 1", dir.path("g.pt").string(), smpl.string())),
                        "--device cuda");
  expect_one_line_error(run_cli(dir, fmt::format("train --out '{}' --body 'smpl:{}' --resume --steps 1", dir.path("none.pt").string(), smpl.string())),
                        "no checkpoint to resume from");
}

TEST(Cli, TrainOnBoxFiguresRecordsTheirShareAndRefusesAllBoxes) {
  test::ScratchDir dir;
  const auto smpl = test::write_synthetic_smpl(dir.path("smpl.npz"));
  // Half the batches box figures (train/trainer.h, batch_generator).
  const CliRun run = run_cli(dir, fmt::format("--threads 1 train --out '{}' --body 'smpl:{}' --stage 1 --steps 4 --batch 1 "
                                              "--validation-pairs 1 --validate-every 4 --box-figures 0.5",
                                              dir.path("m.pt").string(), smpl.string()));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_DOUBLE_EQ(read_model_file(dir.path("m.pt")).metadata["data"]["box_figures"].get<double>(), 0.5);
  expect_one_line_error(run_cli(dir, fmt::format("train --out '{}' --body 'smpl:{}' --box-figures 1 --steps 1", dir.path("b.pt").string(), smpl.string())),
                        "--box-figures");
  expect_one_line_error(run_cli(dir, fmt::format("train --out '{}' --body 'boxes:smpl:{}' --box-figures 0.2 --steps 1", dir.path("b.pt").string(), smpl.string())),
                        "already made of boxes");
}

TEST(Cli, TrainRecipeRerunsTheDataAModelRecordedAndFlagsOverrideIt) {
  test::ScratchDir dir;
  const auto smpl = test::write_synthetic_smpl(dir.path("smpl.npz"));
  const std::string schedule = "--stage 1 --steps 2 --batch 1 --validation-pairs 1 --validate-every 2";
  ASSERT_EQ(run_cli(dir, fmt::format("--threads 1 train --out '{}' --body 'smpl:{}' --vertices 300 --yaw 40 --turn-around 0.5 --box-figures 0.25 {}",
                                     dir.path("a.pt").string(), smpl.string(), schedule))
                .exit_code,
            0);
  const nlohmann::json recorded = read_model_file(dir.path("a.pt")).metadata["data"];
  EXPECT_EQ(recorded["body_spec"], fmt::format("smpl:{}", smpl.string()));
  EXPECT_EQ(recorded["vertices"], 300);
  // Again from the record alone: the same data, so the same losses step by step.
  ASSERT_EQ(run_cli(dir, fmt::format("--threads 1 train --out '{}' --recipe '{}' {}", dir.path("b.pt").string(), dir.path("a.pt").string(), schedule))
                .exit_code,
            0);
  EXPECT_EQ(read_model_file(dir.path("b.pt")).metadata["data"], recorded);
  const auto losses = [&](const char* log) {  // every logged line but its wall time
    std::vector<nlohmann::json> out;
    std::istringstream lines(read_file_bytes(dir.path(log)));
    for (std::string line; std::getline(lines, line);) {
      out.push_back(nlohmann::json::parse(line));
      out.back().erase("seconds");
    }
    return out;
  };
  EXPECT_EQ(losses("b.pt.log.jsonl"), losses("a.pt.log.jsonl"));
  // A flag given beside it wins over the record; the rest stays recorded.
  ASSERT_EQ(run_cli(dir, fmt::format("--threads 1 train --out '{}' --recipe '{}' --yaw 10 {}", dir.path("c.pt").string(), dir.path("a.pt").string(), schedule))
                .exit_code,
            0);
  const nlohmann::json changed = read_model_file(dir.path("c.pt")).metadata["data"];
  EXPECT_DOUBLE_EQ(changed["yaw_degrees"].get<double>(), 10.0);
  EXPECT_DOUBLE_EQ(changed["box_figures"].get<double>(), 0.25);
  expect_one_line_error(run_cli(dir, fmt::format("train --out '{}' --recipe '{}' --steps 1", dir.path("d.pt").string(), dir.path("none.pt").string())),
                        "none.pt");
  // The shipped model's record is older than the resolution's: it asks for --vertices.
  expect_one_line_error(run_cli(dir, fmt::format("train --out '{}' --recipe '{}' --steps 1", dir.path("e.pt").string(), std::string(SKINPOSE_SOURCE_DIR) + "/models/skinpose.pt")),
                        "give --vertices (its network has 1002)");
}

TEST(Cli, DistributedLauncherTrainsTwoRanks) {
  test::ScratchDir dir;
  const auto smpl = test::write_synthetic_smpl(dir.path("smpl.npz"));
  const std::string command =
      fmt::format("SKINPOSE='{}' bash '{}/scripts/train_distributed.sh' 2 --out '{}' --body 'smpl:{}' --stage 1 --steps 2 --batch 1 "
                  "--validation-pairs 1 --validate-every 1 --check-replicas-every 1 > '{}' 2>&1",
                  SKINPOSE_CLI_PATH, SKINPOSE_SOURCE_DIR, dir.path("m.pt").string(), smpl.string(), dir.path("launcher.log").string());
  ASSERT_EQ(std::system(command.c_str()), 0) << read_file_bytes(dir.path("launcher.log"));
  EXPECT_NE(read_file_bytes(dir.path("launcher.log")).find("validation PMD"), std::string::npos);
  for (const char* file : {"m.pt", "m.pt.ckpt", "m.pt.best", "m.pt.log.jsonl", "m.pt.rank1.log"}) EXPECT_TRUE(std::filesystem::exists(dir.path(file))) << file;
  EXPECT_EQ(nlohmann::json::parse(read_file_bytes(dir.path("m.pt.log.jsonl")).substr(0, read_file_bytes(dir.path("m.pt.log.jsonl")).find('\n')))["step"], 1);
  expect_one_line_error(run_cli(dir, fmt::format("train --out '{}' --body 'smpl:{}' --world-size 2 --rank 0 --dist-init udp://x:1",
                                                 dir.path("u.pt").string(), smpl.string())),
                        "expected tcp://HOST:PORT or file://PATH");
  expect_one_line_error(run_cli(dir, fmt::format("train --out '{}' --body 'smpl:{}' --world-size 2 --rank 0 --dist-init tcp://127.0.0.1:1 --dist-timeout 1",
                                                 dir.path("u.pt").string(), smpl.string())),
                        "cannot meet the other ranks");
}

TEST(Cli, GenerateAndRenderRejectBadInput) {
  test::ScratchDir dir;
  expect_one_line_error(run_cli(dir, fmt::format("generate --out '{}' --body smpl:'{}'", dir.path("o").string(), dir.path("none.npz").string())),
                        "none.npz: no such file");
  expect_one_line_error(run_cli(dir, fmt::format("generate --out '{}' --body makehuman:'{}'", dir.path("o").string(), dir.path("nomh").string())),
                        "nomh");
  expect_one_line_error(run_cli(dir, fmt::format("generate --out '{}' --body unicorn", dir.path("o").string())), "--body 'unicorn'");
  const auto smpl = test::write_synthetic_smpl(dir.path("smpl.npz"));
  expect_one_line_error(run_cli(dir, fmt::format("generate --out '{}' --protocol native --body smpl:'{}'", dir.path("o").string(), smpl.string())),
                        "has no native rig");
  const auto smal = test::write_synthetic_smal(dir.path("smal.npz"));
  expect_one_line_error(run_cli(dir, fmt::format("generate --out '{}' --stylised 0.5 --body smal:'{}'", dir.path("o").string(), smal.string())),
                        "--stylised: smal:");
  write_mesh(dir.path("m.obj"), test::cube());
  dir.write("bad.rig.json", "{}");
  expect_one_line_error(run_cli(dir, fmt::format("render '{}' --rig '{}' -o '{}'", dir.path("m.obj").string(), dir.path("bad.rig.json").string(),
                                                 dir.path("x.png").string())),
                        "bad.rig.json");
  EXPECT_FALSE(std::filesystem::exists(dir.path("x.png")));
}

}  // namespace
}  // namespace skinpose
