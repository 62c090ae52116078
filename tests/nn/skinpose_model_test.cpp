#include "skinpose/nn/skinpose_model.h"

#include <torch/torch.h>

#include <gtest/gtest.h>

#include "skinpose/rig/skeleton.h"
#include <fmt/format.h>
#include <torch/serialize/output-archive.h>

#include "skinpose/nn/mesh_topology.h"
#include "skinpose/nn/tensor_fingerprint.h"
#include "skinpose/util/error.h"
#include "skinpose/util/read_file.h"
#include "support/test_meshes.h"
#include "support/tiny_network.h"

namespace skinpose {
namespace {

/// An icosphere jittered so no two kNN distances tie (ties would make the kNN depend on
/// vertex order, which the permutation test must not see).
struct Sphere {
  Mesh mesh = test::icosphere(2);
  torch::Tensor vertices = (vertex_tensor(mesh.vertices) * 0.5 + 0.01 * torch::rand({mesh.vertex_count(), 3})).unsqueeze(0);
  torch::Tensor rings = ring_neighbors(mesh.vertices, mesh.triangles).unsqueeze(0);
};

TEST(NetworkConfig, MatchesTheBodySkeletonAndRoundTrips) {
  const NetworkConfig config = NetworkConfig::standard();
  EXPECT_EQ(config.skeleton, human_skeleton());
  EXPECT_EQ(config_to_json(config_from_json(config_to_json(test::tiny_network()))), config_to_json(test::tiny_network()));
  nlohmann::json broken = config_to_json(config);
  broken["skeleton"]["joint_parents"][3] = 7;
  EXPECT_THROW(config_from_json(broken), InvalidInputError);
}

TEST(NetworkConfig, AConfigFromBeforeSkeletonsWereDataIsTheHumanOne) {
  nlohmann::json old = config_to_json(NetworkConfig::standard());
  old.erase("skeleton");
  old["joint_names"] = human_skeleton().joint_names();
  old["joint_parents"] = human_skeleton().joint_parents();
  EXPECT_EQ(config_from_json(old).skeleton, human_skeleton());
  old["joint_names"][0] = "root";  // not the human skeleton, and no family to say what it is
  EXPECT_THROW(config_from_json(old), InvalidInputError);
}

TEST(NetworkConfig, AnotherSkeletonSizesTheNetworksAndTravelsWithTheConfig) {
  const Skeleton tripod("tripod", {"hub", "left_leg", "right_leg", "tail"}, {-1, 0, 0, 0});
  NetworkConfig config = test::tiny_network();
  config.skeleton = tripod;
  config.sparse_top_k = 2;
  EXPECT_EQ(config_from_json(config_to_json(config)).skeleton, tripod);
  torch::manual_seed(0);
  SkinposeModel model(config);
  const Sphere s;
  const RigPrediction rig = model->rigging->forward(s.vertices, s.rings);
  EXPECT_EQ(rig.joints.sizes(), (std::vector<int64_t>{1, 4, 3}));
  EXPECT_EQ(rig.confidences.sizes(), (std::vector<int64_t>{1, s.mesh.vertex_count(), 4}));
}

TEST(SkinposeModel, OutputShapesAndSparseWeights) {
  torch::manual_seed(0);
  SkinposeModel model(test::tiny_network());
  const Sphere s;
  const RigPrediction rig = model->rigging->forward(s.vertices, s.rings);
  const int64_t v = s.mesh.vertex_count();
  EXPECT_EQ(rig.confidences.sizes(), (std::vector<int64_t>{1, v, 24}));
  EXPECT_EQ(rig.joints.sizes(), (std::vector<int64_t>{1, 24, 3}));
  EXPECT_TRUE(((rig.weights > 0).sum(-1) == 4).all().item<bool>());
  EXPECT_TRUE(torch::allclose(rig.weights.sum(-1), torch::ones({1, v}), 1e-5, 1e-5));
  const TransferInput input{s.vertices, s.rings, rig.weights, rig.joints, s.vertices.flip(1), s.rings, rig.weights.flip(1), rig.joints};
  EXPECT_EQ(model->transfer->forward(input).sizes(), (std::vector<int64_t>{1, v, 3}));
}

TEST(SkinposeModel, PoseRigsBothMeshesInOnePassAndTransfersWithThoseRigs) {
  torch::manual_seed(0);
  SkinposeModel model(test::tiny_network());
  const Sphere s;
  const torch::Tensor reference = s.vertices.flip(1) * 1.1;
  TransferInput input{s.vertices, s.rings, torch::Tensor(), torch::Tensor(), reference, s.rings, torch::Tensor(), torch::Tensor()};
  const PosePrediction posed = model->pose(input);
  // The same as rigging each mesh apart and handing those rigs to the transfer net.
  const RigPrediction source_rig = model->rigging->forward(s.vertices, s.rings), reference_rig = model->rigging->forward(reference, s.rings);
  EXPECT_TRUE(torch::allclose(posed.rigs.joints, torch::cat({source_rig.joints, reference_rig.joints}), 1e-5, 1e-6));
  TransferInput apart = input;
  apart.source_weights = source_rig.weights, apart.source_joints = source_rig.joints;
  apart.reference_weights = reference_rig.weights, apart.reference_joints = reference_rig.joints;
  EXPECT_TRUE(torch::allclose(posed.posed, model->transfer->forward(apart), 1e-4, 1e-5));
  EXPECT_TRUE(posed.posed.requires_grad());
  EXPECT_TRUE(posed.rigs.joints.requires_grad());
  // Frozen rigs carry no gradient; without the transfer only the rigs come back.
  const PosePrediction frozen = model->pose(input, {.rigs = RigSource::frozen, .transfer = false});
  EXPECT_FALSE(frozen.rigs.joints.requires_grad());
  EXPECT_FALSE(frozen.posed.defined());
  // Ground-truth rigs: the input's own, and no rigging pass.
  const PosePrediction truth = model->pose(apart, {.rigs = RigSource::ground_truth});
  EXPECT_FALSE(truth.rigs.joints.defined());
  EXPECT_TRUE(torch::equal(truth.posed, model->transfer->forward(apart)));
  // A batch rigs its sources and references together: they must share a vertex count.
  input.reference_vertices = reference.narrow(1, 0, 10);
  EXPECT_THROW(model->pose(input), InvalidInputError);
}

TEST(SkinposeModel, InvariantToVertexPermutation) {
  torch::manual_seed(0);
  SkinposeModel model(test::tiny_network());
  const Sphere s;
  const int64_t v = s.mesh.vertex_count();
  const torch::Tensor order = torch::randperm(v, torch::kLong);
  torch::Tensor inverse = torch::empty_like(order);
  inverse.index_put_({order}, torch::arange(v, torch::kLong));
  // Permuting vertices relabels the rings' indices too.
  const torch::Tensor permuted_vertices = s.vertices.index_select(1, order);
  const torch::Tensor permuted_rings = inverse.index({s.rings.index_select(1, order)});
  const torch::NoGradGuard no_grad;
  const RigPrediction a = model->rigging->forward(s.vertices, s.rings);
  const RigPrediction b = model->rigging->forward(permuted_vertices, permuted_rings);
  EXPECT_TRUE(torch::allclose(b.weights, a.weights.index_select(1, order), 1e-4, 1e-5));
  EXPECT_TRUE(torch::allclose(b.joints, a.joints, 1e-4, 1e-5));
  const TransferInput original{s.vertices, s.rings, a.weights, a.joints, s.vertices * 1.1, s.rings, a.weights, a.joints};
  const TransferInput shuffled{permuted_vertices, permuted_rings, b.weights, b.joints, s.vertices * 1.1, s.rings, a.weights, a.joints};
  EXPECT_TRUE(torch::allclose(model->transfer->forward(shuffled), model->transfer->forward(original).index_select(1, order), 1e-4, 1e-5));
}

TEST(SkinposeModel, SaveLoadGivesIdenticalOutputs) {
  torch::manual_seed(0);
  test::ScratchDir dir;
  SkinposeModel model(test::tiny_network());
  save_model(dir.path("m.pt"), model, {{"note", "test"}});
  LoadedModel loaded = load_model(dir.path("m.pt"));
  EXPECT_EQ(loaded.metadata["note"], "test");
  const Sphere s;
  const torch::NoGradGuard no_grad;
  EXPECT_TRUE(torch::equal(model->rigging->forward(s.vertices, s.rings).joints, loaded.model->rigging->forward(s.vertices, s.rings).joints));
}

/// A model file written by hand: `version`, `config` as the config, the model's weights, and
/// (when `fingerprint`) their fingerprint.
std::filesystem::path write_model_by_hand(const test::ScratchDir& dir, const std::string& name, SkinposeModel& model, int64_t version,
                                          const NetworkConfig& config, bool fingerprint) {
  torch::serialize::OutputArchive archive;
  archive.write("skinpose_format_version", torch::tensor(version));
  const std::string text = config_to_json(config).dump();
  archive.write("skinpose_config", torch::from_blob(const_cast<char*>(text.data()), {static_cast<int64_t>(text.size())}, torch::kUInt8).clone());
  if (fingerprint) archive.write("skinpose_weights_fingerprint", torch::tensor(static_cast<int64_t>(weights_fingerprint(*model))));
  torch::serialize::OutputArchive weights;
  model->save(weights);
  archive.write("weights", weights);
  archive.save_to(dir.path(name).string());
  return dir.path(name);
}

/// The message of what `load_model(path)` throws as `Expected`.
template <typename Expected>
std::string load_error(const std::filesystem::path& path) {
  try {
    load_model(path);
  } catch (const Expected& error) {
    return error.what();
  }
  return "(loaded)";
}

TEST(SkinposeModel, SavesFormatThreeThatReadsWithoutLibTorch) {
  torch::manual_seed(0);
  test::ScratchDir dir;
  SkinposeModel model(test::tiny_network());
  save_model(dir.path("m.pt"), model, {{"note", "test"}});
  const ModelFile file = read_model_file(dir.path("m.pt"));
  EXPECT_EQ(file.parameters.size(), model->parameters().size());
  EXPECT_EQ(weights_fingerprint(*model_from_file(file, "m.pt")), weights_fingerprint(*model));
}

TEST(SkinposeModel, LibTorchArchivesOfAnotherVersionOrConfigAreOneLineErrorsAndVersionsOneAndTwoStillLoad) {
  torch::manual_seed(0);
  test::ScratchDir dir;
  SkinposeModel model(test::tiny_network());
  const std::string future = load_error<InvalidInputError>(write_model_by_hand(dir, "v99.pt", model, 99, model->config(), true));
  EXPECT_EQ(future, fmt::format("{}: model format version 99, this skinpose reads version {}", dir.path("v99.pt").string(), kModelFormatVersion));
  NetworkConfig wider = test::tiny_network();
  wider.rig_head_width *= 2;
  const std::string other = load_error<InvalidInputError>(write_model_by_hand(dir, "other.pt", model, kFingerprintedLibTorchFormatVersion, wider, true));
  EXPECT_EQ(other.rfind(dir.path("other.pt").string() + ": weights do not match the config", 0), 0u) << other;
  EXPECT_EQ(other.find('\n'), std::string::npos) << other;
  const std::string unchecked = load_error<ParseError>(write_model_by_hand(dir, "nofp.pt", model, kFingerprintedLibTorchFormatVersion, model->config(), false));
  EXPECT_NE(unchecked.find("damaged model file"), std::string::npos) << unchecked;
  // Files from before fingerprints load as they did.
  const LoadedModel old = load_model(write_model_by_hand(dir, "v1.pt", model, kUnfingerprintedModelFormatVersion, model->config(), false));
  EXPECT_EQ(weights_fingerprint(*old.model), weights_fingerprint(*model));
  // Format 2 loads, and saving it again writes format 3 (what `skinpose upgrade-model` does).
  LoadedModel two = load_model(write_model_by_hand(dir, "v2.pt", model, kFingerprintedLibTorchFormatVersion, model->config(), true));
  EXPECT_EQ(weights_fingerprint(*two.model), weights_fingerprint(*model));
  EXPECT_THROW(read_model_file(dir.path("v2.pt")), LibTorchModelFileError);
  save_model(dir.path("v3.pt"), two.model);
  EXPECT_EQ(weights_fingerprint(*load_model(dir.path("v3.pt")).model), weights_fingerprint(*model));
}

TEST(TensorFingerprint, ChangesWithOneBit) {
  const torch::Tensor a = torch::arange(1000, torch::kFloat);
  torch::Tensor b = a.clone();
  EXPECT_EQ(tensor_fingerprint({a}), tensor_fingerprint({b}));
  b[517] = std::nextafter(b[517].item<float>(), 1e9f);
  EXPECT_NE(tensor_fingerprint({a}), tensor_fingerprint({b}));
  EXPECT_NE(tensor_fingerprint({a, b}), tensor_fingerprint({b, a}));
}

TEST(SkinposeModel, BadModelFilesAreOneLineErrors) {
  test::ScratchDir dir;
  SkinposeModel model(test::tiny_network());
  save_model(dir.path("m.pt"), model);
  std::string bytes = read_file_bytes(dir.path("m.pt"));
  bytes.resize(bytes.size() / 2);
  EXPECT_THROW(load_model(dir.write("cut.pt", bytes)), ParseError);
  EXPECT_THROW(load_model(dir.write("junk.pt", "hello")), ParseError);
  EXPECT_THROW(load_model(dir.path("missing.pt")), IoError);
  try {
    load_model(dir.write("cut2.pt", bytes));
  } catch (const Error& error) {
    EXPECT_EQ(std::string(error.what()).find('\n'), std::string::npos);
  }
}

}  // namespace
}  // namespace skinpose
