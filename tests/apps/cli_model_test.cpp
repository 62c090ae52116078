// The commands that run a model: rig, transfer, eval, on a tiny untrained network (what is
// checked is the plumbing: files, formats, vertex order, errors; quality is `eval`'s job).
#include <sys/wait.h>

#include <cstdlib>

#include <assimp/Importer.hpp>
#include <assimp/scene.h>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <torch/serialize/output-archive.h>
#include <torch/torch.h>

#include "apps/cli_run.h"
#include "skinpose/rig/skeleton.h"
#include "skinpose/io/animation.h"
#include "skinpose/io/mesh_io.h"
#include "skinpose/mesh/rig.h"
#include "skinpose/nn/skinpose_model.h"
#include "skinpose/nn/tensor_fingerprint.h"
#include "skinpose/util/json_file.h"
#include "support/synthetic_smpl.h"
#include "support/tiny_network.h"

namespace skinpose {
namespace {

/// A tiny model file and an elongated sphere ("body") to rig, in a scratch folder.
struct Fixture {
  test::ScratchDir dir;
  std::string model = dir.path("tiny.pt").string();

  Fixture() {
    torch::manual_seed(2);
    NetworkConfig config = test::tiny_network();
    config.network_vertices = 300;
    SkinposeModel network(config);
    save_model(model, network);
  }

  std::string body(const std::string& name, int subdivisions, float height) const {
    Mesh mesh = test::icosphere(subdivisions);
    mesh.vertices.col(1) *= height;
    write_mesh(dir.path(name), mesh);
    return dir.path(name).string();
  }
};

TEST(CliModel, RigWritesJsonAndAGlbSkinThatAssimpReads) {
  const Fixture f;
  const std::string mesh = f.body("body.obj", 4, 2.0f);  // 2562 vertices, rigged at ~300
  const CliRun json = run_cli(f.dir, fmt::format("--threads 1 rig '{}' -o '{}' --model '{}'", mesh, f.dir.path("r.json").string(), f.model));
  ASSERT_EQ(json.exit_code, 0) << json.err;
  const Rig rig = read_rig(f.dir.path("r.json"));
  EXPECT_EQ(rig.vertex_count(), 2562);
  EXPECT_EQ(rig.joint_names, human_skeleton().joint_names());

  const CliRun glb = run_cli(f.dir, fmt::format("--threads 1 rig '{}' -o '{}' --model '{}'", mesh, f.dir.path("r.glb").string(), f.model));
  ASSERT_EQ(glb.exit_code, 0) << glb.err;
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(f.dir.path("r.glb").string(), 0);
  ASSERT_NE(scene, nullptr) << importer.GetErrorString();
  ASSERT_EQ(scene->mNumMeshes, 1u);
  const aiMesh* out = scene->mMeshes[0];
  EXPECT_EQ(out->mNumVertices, 2562u);
  EXPECT_EQ(out->mNumBones, 24u);  // assimp lists every joint the skin names
  std::vector<float> total(out->mNumVertices, 0.0f);
  for (unsigned b = 0; b < out->mNumBones; ++b) {
    EXPECT_GE(human_skeleton().index(out->mBones[b]->mName.C_Str()), 0) << out->mBones[b]->mName.C_Str();
    for (unsigned w = 0; w < out->mBones[b]->mNumWeights; ++w) total[out->mBones[b]->mWeights[w].mVertexId] += out->mBones[b]->mWeights[w].mWeight;
  }
  for (const float t : total) EXPECT_NEAR(t, 1.0f, 1e-5f);
  // The joint nodes form the skeleton's tree: the pelvis is the parent of both hips.
  const aiNode* hip = scene->mRootNode->FindNode("left_hip");
  ASSERT_NE(hip, nullptr);
  EXPECT_STREQ(hip->mParent->mName.C_Str(), "pelvis");
}

class CliTransfer : public ::testing::TestWithParam<const char*> {};

TEST_P(CliTransfer, KeepsTheSourceVerticesAndFaces) {
  const Fixture f;
  const std::string extension = GetParam();
  const std::string source = f.body("s" + extension, 4, 2.0f);
  const std::string reference = f.body("r.obj", 3, 1.5f);
  const std::string out = f.dir.path("out" + extension).string();
  const CliRun run = run_cli(f.dir, fmt::format("--threads 1 transfer --source '{}' --reference '{}' -o '{}' --model '{}' --render '{}' --report '{}'", source,
                                                reference, out, f.model, f.dir.path("view.png").string(), f.dir.path("reading.json").string()));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  // The report says in JSON what the printed reading says.
  const nlohmann::json report = read_json_file(f.dir.path("reading.json"));
  EXPECT_NE(run.out.find(report.at("reading").get<std::string>()), std::string::npos) << report.dump();
  EXPECT_EQ(report.at("explained").get<bool>(), !report.at("fit_distance_m").is_null());
  EXPECT_FALSE(report.at("source").at("by_skeleton").get<bool>());  // generated meshes carry no skin
  EXPECT_TRUE(report.at("reference").at("read").is_string());
  // What was detected, one line per mesh.
  EXPECT_NE(run.out.find(source + ": up +y, front +z ("), std::string::npos) << run.out;
  EXPECT_NE(run.out.find(reference + ": up +y, front +z ("), std::string::npos) << run.out;
  const Mesh in = read_mesh(source), result = read_mesh(out);
  EXPECT_EQ(result.vertex_count(), in.vertex_count());
  EXPECT_EQ(result.triangles, in.triangles);
  EXPECT_TRUE(result.vertices.allFinite());
  EXPECT_EQ(result.skin.has_value(), extension == ".glb");  // GLB keeps the rig
  EXPECT_EQ(read_file_bytes(f.dir.path("view.png")).substr(1, 3), "PNG");
}

INSTANTIATE_TEST_SUITE_P(Formats, CliTransfer, ::testing::Values(".obj", ".ply", ".glb"));

TEST(CliModel, TransferOfASequenceWritesOneFramePerReference) {
  const Fixture f;
  const std::string source = f.body("s.obj", 4, 2.0f);
  std::filesystem::create_directories(f.dir.path("walk"));
  for (int t = 0; t < 4; ++t) f.body(fmt::format("walk/{:04d}.ply", t), 3, 1.2f + 0.1f * static_cast<float>(t));
  f.dir.write("walk/notes.txt", "not a mesh");
  // --no-fit-rolls: the speed of a sequence of standing bodies (a four-legged model's rolls, infer/lying.h).
  const CliRun run = run_cli(f.dir, fmt::format("--threads 1 transfer --source '{}' --reference-sequence '{}' -o '{}' --model '{}' --batch 3 --no-fit-rolls", source,
                                                f.dir.path("walk").string(), f.dir.path("out").string(), f.model));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("4 frames"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("frames/s"), std::string::npos) << run.out;
  for (int t = 0; t < 4; ++t) {
    const Mesh frame = read_mesh(f.dir.path(fmt::format("out/{:04d}.obj", t)));
    EXPECT_EQ(frame.vertex_count(), 2562);
  }
  expect_one_line_error(run_cli(f.dir, fmt::format("transfer --source '{}' --reference-sequence '{}' -o '{}' --model '{}'", source,
                                                   f.dir.path("nowhere").string(), f.dir.path("o2").string(), f.model)),
                        "nowhere");
  expect_one_line_error(run_cli(f.dir, fmt::format("transfer --source '{}' -o '{}' --model '{}'", source, f.dir.path("o3").string(), f.model)),
                        "--reference");
}

TEST(CliModel, ASequenceIntoAGlbIsOneAnimatedRigThatPlaysItsFramesWithinTheStatedError) {
  // The shipped model on the bundled examples: a body posed like three poses.
  test::ScratchDir dir;
  const std::filesystem::path examples = std::filesystem::path(SKINPOSE_SOURCE_DIR) / "examples" / "bodies";
  std::filesystem::create_directories(dir.path("poses"));
  for (int t = 1; t <= 3; ++t) std::filesystem::copy_file(examples / fmt::format("pose_{}.ply", t), dir.path(fmt::format("poses/pose_{}.ply", t)));
  const std::string source = (examples / "body_1.ply").string(), poses = dir.path("poses").string();
  // Unsmoothed, so that -o DIR's meshes are the animated run's frames (smoothing keeps an
  // animated rig's joints joined, infer/sequence_transfer.h).
  const CliRun animated = run_cli(dir, fmt::format("--threads 2 transfer --source '{}' --reference-sequence '{}' -o '{}' --fps 10 --smoothing 0", source,
                                                   poses, dir.path("walk.glb").string()));
  ASSERT_EQ(animated.exit_code, 0) << animated.err;
  const std::size_t said = animated.out.find("plain skinning is ");
  ASSERT_NE(said, std::string::npos) << animated.out;
  const double stated_max = std::stod(animated.out.substr(said + 18));
  const CliRun meshes = run_cli(dir, fmt::format("--threads 2 transfer --source '{}' --reference-sequence '{}' -o '{}' --format .ply --smoothing 0",
                                                 source, poses, dir.path("frames").string()));
  ASSERT_EQ(meshes.exit_code, 0) << meshes.err;

  // Our own glTF reader plays it: the source bound at rest to its 24 joints, one animation of
  // three keys 0.1 s apart, each frame within the stated error of the per-frame mesh.
  const Mesh rest = read_mesh(source);
  const Mesh bound = read_mesh(dir.path("walk.glb"));
  ASSERT_TRUE(bound.skin);
  EXPECT_EQ(bound.skin->joint_count(), 24);
  EXPECT_LT((bound.vertices - rest.vertices).cwiseAbs().maxCoeff(), 1e-6f);
  const AnimationFrames played = sample_animation(dir.path("walk.glb"), 10.0);
  EXPECT_EQ(played.name, "poses");
  ASSERT_EQ(played.frames.size(), 3u);
  const float height = (rest.vertices.colwise().maxCoeff() - rest.vertices.colwise().minCoeff()).maxCoeff();
  for (int t = 1; t <= 3; ++t) {
    const Mesh frame = read_mesh(dir.path(fmt::format("frames/pose_{}.ply", t)));
    const double gap = 1000.0 * (played.frames[static_cast<std::size_t>(t - 1)].vertices - frame.vertices).rowwise().norm().maxCoeff() / height;
    EXPECT_LE(gap, stated_max + 0.01) << "frame " << t;
  }
  expect_one_line_error(run_cli(dir, fmt::format("transfer --source '{}' --reference-sequence '{}' -o '{}' --exact", source, poses,
                                                 dir.path("frames2").string())),
                        "--exact");
}

// Characters nobody here made, from Debian's assimp-testmodels (scripts/setup.sh installs
// it): HUMAN.blend ("redistribution and reuse allowed for any purpose", Tobias Rittig) and
// BCN_Epileptic.X (BSD, assimp). Read where Debian puts them, never copied into the project.
TEST(CliModel, RealCharactersInOtherFormatsAndFramesKeepTheirVertices) {
  const std::filesystem::path models = "/usr/share/assimp/models";
  if (!std::filesystem::exists(models / "BLEND/HUMAN.blend") || !std::filesystem::exists(models / "X/BCN_Epileptic.X")) {
    GTEST_SKIP() << "assimp-testmodels not installed (apt-get install assimp-testmodels)";
  }
  const Fixture f;
  const std::string reference = f.body("r.obj", 3, 2.0f);
  for (const char* character : {"BLEND/HUMAN.blend", "X/BCN_Epileptic.X"}) {
    const std::string source = (models / character).string();
    const Mesh in = read_mesh(source);
    const CliRun run = run_cli(f.dir, fmt::format("--threads 1 transfer --source '{}' --up z --reference '{}' --reference-up y -o '{}' --model '{}'", source,
                                                  reference, f.dir.path("out.glb").string(), f.model));
    ASSERT_EQ(run.exit_code, 0) << character << ": " << run.err;
    const Mesh out = read_mesh(f.dir.path("out.glb"));
    EXPECT_EQ(out.vertex_count(), in.vertex_count()) << character;  // seam-split vertices stay split
    EXPECT_EQ(out.triangles, in.triangles) << character;
    ASSERT_TRUE(out.skin.has_value());
    EXPECT_EQ(out.skin->joint_count(), 24);
  }
}

// A glTF character from outside: assimp's own exporter (assimp-utils) turns BCN_Epileptic.X
// into a skinned, animated GLB ("Epileptisch", 3.3 s), which is then a source, and a
// reference sequence played back from its animation.
TEST(CliModel, AnAnimatedGlbFromAssimpIsASourceAndAReferenceSequence) {
  const std::filesystem::path character = "/usr/share/assimp/models/X/BCN_Epileptic.X";
  if (!std::filesystem::exists(character) || !std::filesystem::exists("/usr/bin/assimp")) {
    GTEST_SKIP() << "assimp-testmodels or assimp-utils not installed (apt-get install assimp-testmodels assimp-utils)";
  }
  const Fixture f;
  const std::string glb = f.dir.path("bcn.glb").string();
  ASSERT_EQ(std::system(fmt::format("/usr/bin/assimp export '{}' '{}' -fglb2 > /dev/null", character.string(), glb).c_str()), 0);
  const Mesh character_mesh = read_mesh(glb);
  const std::string body = f.body("body.obj", 3, 2.0f);

  const CliRun posed = run_cli(f.dir, fmt::format("--threads 1 transfer --source '{}' --reference '{}' -o '{}' --model '{}'", glb, body,
                                                  f.dir.path("posed.glb").string(), f.model));
  ASSERT_EQ(posed.exit_code, 0) << posed.err;
  const Mesh out = read_mesh(f.dir.path("posed.glb"));
  EXPECT_EQ(out.vertex_count(), character_mesh.vertex_count());
  EXPECT_EQ(out.triangles, character_mesh.triangles);

  const CliRun sequence = run_cli(f.dir, fmt::format("--threads 1 transfer --source '{}' --reference-sequence '{}' --fps 2 -o '{}' --model '{}'",
                                                     body, glb, f.dir.path("frames").string(), f.model));
  ASSERT_EQ(sequence.exit_code, 0) << sequence.err;
  EXPECT_NE(sequence.out.find("7 frames"), std::string::npos) << sequence.out;  // 0, 0.5, …, 3 s of 3.3
  const int body_vertices = read_mesh(body).vertex_count();
  for (int t = 0; t < 7; ++t) EXPECT_EQ(read_mesh(f.dir.path(fmt::format("frames/{:04d}.obj", t))).vertex_count(), body_vertices);
  expect_one_line_error(run_cli(f.dir, fmt::format("transfer --source '{}' --reference-sequence '{}' -o '{}' --model '{}'", body,
                                                   f.dir.path("posed.glb").string(), f.dir.path("none").string(), f.model)),
                        "has no animation");
}

TEST(CliModel, EvalPrintsEveryRowAndWritesJson) {
  const Fixture f;
  const auto smpl = test::write_synthetic_smpl(f.dir.path("smpl.npz"));
  ASSERT_EQ(run_cli(f.dir, fmt::format("generate --out '{}' --pairs 2 --seed 3 --body 'smpl:{}' --full-resolution", f.dir.path("pairs").string(),
                                       smpl.string())).exit_code, 0);
  const CliRun run = run_cli(f.dir, fmt::format("--threads 1 eval --pairs '{}' --model '{}' --json '{}'", f.dir.path("pairs").string(), f.model,
                                                f.dir.path("report.json").string()));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  for (const char* row : {"tiny.pt", "N(D) skeleton LBS", "oracle rig + N(D)", "identity", "generated protocol", "torn"}) {
    EXPECT_NE(run.out.find(row), std::string::npos) << row;
  }
  const nlohmann::json report = nlohmann::json::parse(read_file_bytes(f.dir.path("report.json")));
  EXPECT_EQ(report["pairs"], 2);
  EXPECT_EQ(report["protocol"], "generated");
  EXPECT_EQ(report["rows"].size(), 4u);
  EXPECT_TRUE(report["rows"][3].contains("torn_percent"));
  // Per pair, the mean of the pairs' torn edges is the row's.
  for (const auto& row : report["rows"]) {
    ASSERT_EQ(row["pair_torn_percent"].size(), 2u) << row["method"];
    EXPECT_NEAR(0.5 * (row["pair_torn_percent"][0].get<double>() + row["pair_torn_percent"][1].get<double>()), row["torn_percent"].get<double>(), 1e-9);
  }
  // Diffused weights change the model's row and leave the identity's alone.
  const CliRun diffused = run_cli(f.dir, fmt::format("--threads 1 eval --pairs '{}' --model '{}' --weight-diffusion 5 --json '{}'",
                                                     f.dir.path("pairs").string(), f.model, f.dir.path("diffused.json").string()));
  ASSERT_EQ(diffused.exit_code, 0) << diffused.err;
  const nlohmann::json again = nlohmann::json::parse(read_file_bytes(f.dir.path("diffused.json")));
  EXPECT_NE(again["rows"][0]["pmd_1e4"], report["rows"][0]["pmd_1e4"]);
  EXPECT_EQ(again["rows"][3]["pmd_1e4"], report["rows"][3]["pmd_1e4"]);
}

TEST(CliModel, EvalNoiseSweepPrintsTheCurveAndDrawsItsPictures) {
  const Fixture f;
  const auto smpl = test::write_synthetic_smpl(f.dir.path("smpl.npz"));
  ASSERT_EQ(run_cli(f.dir, fmt::format("generate --out '{}' --pairs 2 --seed 3 --body 'smpl:{}' --full-resolution", f.dir.path("pairs").string(),
                                       smpl.string())).exit_code, 0);
  const CliRun run = run_cli(f.dir, fmt::format("--threads 1 eval --pairs '{0}/pairs' --model '{1}' --noise 0,1 --json '{0}/noise.json' --plot '{0}/curve.png' "
                                                "--picture '{0}/noisy.png'", f.dir.path("").string(), f.model));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("against the noise sigma"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("noise sigma 1% of the height"), std::string::npos) << run.out;
  const nlohmann::json report = nlohmann::json::parse(read_file_bytes(f.dir.path("noise.json")));
  ASSERT_EQ(report["reports"].size(), 2u);
  EXPECT_EQ(report["reports"][1]["reference_noise"], 0.01);
  for (const char* png : {"curve.png", "noisy.png"}) EXPECT_EQ(read_file_bytes(f.dir.path(png)).substr(1, 3), "PNG") << png;
  expect_one_line_error(run_cli(f.dir, fmt::format("--threads 1 eval --pairs '{0}/pairs' --model '{1}' --plot '{0}/x.png'", f.dir.path("").string(), f.model)),
                        "--noise");
  // A fit stopped early must be one the gate would refuse: a stop below the gate is an error.
  expect_one_line_error(run_cli(f.dir, fmt::format("--threads 1 eval --pairs '{0}/pairs' --model '{1}' --fit-accept 0.1 --fit-abandon 0.05",
                                                   f.dir.path("").string(), f.model)),
                        "--fit-abandon 0.05 is below --fit-accept 0.1");
}

TEST(CliModel, BenchTimesEveryStepAsJson) {
  const Fixture f;
  const auto smpl = test::write_synthetic_smpl(f.dir.path("smpl.npz"));
  const CliRun run = run_cli(f.dir, fmt::format("--threads 1 bench --json --repeat 1 --model '{}' --body 'smpl:{}'", f.model, smpl.string()));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json report = nlohmann::json::parse(run.out);
  ASSERT_EQ(report["rows"].size(), 12u);
  for (const auto& row : report["rows"]) EXPECT_GT(row["median_ms"].get<double>(), 0.0) << row["what"];
  EXPECT_EQ(report["rows"][0]["what"].get<std::string>().rfind("process: skinpose info", 0), 0u);
  EXPECT_EQ(report["rows"][1]["what"].get<std::string>().rfind("process: skinpose transfer", 0), 0u);
  EXPECT_NE(report["rows"][9]["what"].get<std::string>().find("fit steps"), std::string::npos);
  EXPECT_GT(report["rows"][10]["frames_per_second"].get<double>(), 0.0);
  EXPECT_NE(report["rows"][11]["what"].get<std::string>().find("vertices"), std::string::npos);  // the full-resolution sequence
  EXPECT_GT(report["rows"][11]["frames_per_second"].get<double>(), 0.0);
}

TEST(CliModel, BadModelsAndOutputsAreOneLineErrors) {
  const Fixture f;
  const std::string mesh = f.body("body.obj", 3, 2.0f);
  const std::string truncated = f.dir.write("cut.pt", read_file_bytes(f.model).substr(0, 2000)).string();
  expect_one_line_error(run_cli(f.dir, fmt::format("rig '{}' -o '{}' --model '{}'", mesh, f.dir.path("r.json").string(), truncated)), "cut.pt");
  expect_one_line_error(run_cli(f.dir, fmt::format("rig '{}' -o '{}' --model '{}'", mesh, f.dir.path("r.json").string(), f.dir.path("none.pt").string())),
                        "none.pt");
  expect_one_line_error(run_cli(f.dir, fmt::format("rig '{}' -o '{}' --model '{}'", mesh, f.dir.path("r.txt").string(), f.model)), "r.txt");
  expect_one_line_error(run_cli(f.dir, fmt::format("transfer --source '{}' --reference '{}' -o '{}' --model '{}'", mesh, f.dir.path("no.obj").string(),
                                                   f.dir.path("o.obj").string(), f.model)),
                        "no.obj");
  EXPECT_FALSE(std::filesystem::exists(f.dir.path("r.json")));
  EXPECT_FALSE(std::filesystem::exists(f.dir.path("o.obj")));
}

TEST(CliModel, AFormatTwoModelIsNamedAndUpgradeModelMakesItRun) {
  const Fixture f;
  const std::string mesh = f.body("body.obj", 3, 2.0f);
  // A format-2 file, as `skinpose train` wrote them before format 3.
  torch::manual_seed(2);
  NetworkConfig config = test::tiny_network();
  config.network_vertices = 300;
  SkinposeModel network(config);
  torch::serialize::OutputArchive archive, weights;
  archive.write("skinpose_format_version", torch::tensor(static_cast<int64_t>(kFingerprintedLibTorchFormatVersion)));
  const std::string text = config_to_json(config).dump();
  archive.write("skinpose_config", torch::from_blob(const_cast<char*>(text.data()), {static_cast<int64_t>(text.size())}, torch::kUInt8).clone());
  archive.write("skinpose_weights_fingerprint", torch::tensor(static_cast<int64_t>(weights_fingerprint(*network))));
  network->save(weights);
  archive.write("weights", weights);
  const std::string old = f.dir.path("old.pt").string(), upgraded = f.dir.path("new.pt").string();
  archive.save_to(old);
  const std::string rig = fmt::format("rig '{}' -o '{}' --model ", mesh, f.dir.path("r.json").string());
  expect_one_line_error(run_cli(f.dir, rig + "'" + old + "'"), "skinpose upgrade-model");
  const CliRun upgrade = run_cli(f.dir, fmt::format("upgrade-model '{}' -o '{}'", old, upgraded));
  ASSERT_EQ(upgrade.exit_code, 0) << upgrade.err;
  const CliRun run = run_cli(f.dir, rig + "'" + upgraded + "'");
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(weights_fingerprint(*load_model(upgraded).model), weights_fingerprint(*network));
}

}  // namespace
}  // namespace skinpose

namespace skinpose {
namespace {

/// Runs a shell script in the fixture's folder; $SKINPOSE is the CLI. Returns its exit code.
int run_script(const Fixture& f, const std::string& script) {
  const std::string command = fmt::format("cd '{}' && SKINPOSE='{}' sh -c '{}' > out.txt 2> err.txt", f.dir.path("").string(), SKINPOSE_CLI_PATH, script);
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(CliModel, ServeStopsCleanlyOnSigtermAndNamesAPortInUse) {
  const Fixture f;
  // SIGTERM once it serves: a clean stop exits 0.
  const std::string serve = fmt::format("\"$SKINPOSE\" --threads 1 serve --port 0 --model {}", f.model);
  EXPECT_EQ(run_script(f, serve + " > banner.txt & pid=$!; sleep 2; kill -TERM $pid; wait $pid"), 0) << read_file_bytes(f.dir.path("err.txt"));
  EXPECT_NE(read_file_bytes(f.dir.path("banner.txt")).find("skinpose: serving on http://127.0.0.1:"), std::string::npos);
  // A port that another server holds: one line naming it, non-zero.
  const int busy = run_script(f, serve + " > banner.txt & pid=$!; sleep 2; port=$(sed -n \"s/.*:\\([0-9]*\\) .*/\\1/p\" banner.txt); " +
                                     "\"$SKINPOSE\" serve --port $port --model " + f.model + "; status=$?; kill -TERM $pid; wait $pid; exit $status");
  EXPECT_NE(busy, 0);
  const std::string err = read_file_bytes(f.dir.path("err.txt"));
  EXPECT_EQ(err.rfind("skinpose: error: serve: cannot listen on 127.0.0.1:", 0), 0u) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
}

}  // namespace
}  // namespace skinpose
