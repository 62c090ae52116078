// The forward pass without LibTorch against LibTorch's, on the same weights: the networks'
// outputs and the whole of `rig` and `transfer` (weight diffusion, pose fitting) agree within
// 1e-4 — on tiny random networks always, and on the shipped model on several meshes.
#include "skinpose/forward/forward_networks.h"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <gtest/gtest.h>
#include <torch/torch.h>

#include "skinpose/data/pair_generator.h"
#include "skinpose/infer/network_mesh.h"
#include "skinpose/infer/pose_transfer.h"
#include "skinpose/infer/rig_prediction.h"
#include "skinpose/mesh/geometry.h"
#include "skinpose/nn/torch_networks.h"
#include "support/makehuman_suite.h"
#include "support/test_meshes.h"
#include "support/tiny_network.h"

namespace skinpose {
namespace {

constexpr float kTolerance = 1e-4f;

template <typename A, typename B>
float max_difference(const A& a, const B& b) {
  EXPECT_EQ(a.rows(), b.rows());
  EXPECT_EQ(a.cols(), b.cols());
  if (a.rows() != b.rows() || a.cols() != b.cols()) return 1e9f;
  return (a - b).cwiseAbs().maxCoeff();
}

/// A rig's weights as a dense [V,J] matrix.
FeatureMatrix dense_weights(const Rig& rig) {
  FeatureMatrix dense = FeatureMatrix::Zero(rig.vertex_count(), rig.joint_count());
  for (int v = 0; v < rig.vertex_count(); ++v) {
    for (Eigen::Index s = 0; s < rig.vertex_joints.cols(); ++s) dense(v, rig.vertex_joints(v, s)) += rig.vertex_weights(v, s);
  }
  return dense;
}

/// A closed surface of about a person's area, in meters, stretched and leaning.
Mesh body_like(int subdivisions, float height, float lean, unsigned seed) {
  Mesh mesh = test::icosphere(subdivisions);
  mesh.vertices.col(1) *= height;
  mesh.vertices.col(0) += lean * mesh.vertices.col(1).cwiseAbs2();
  mesh.vertices *= static_cast<float>(std::sqrt(1.5 / surface_area(mesh)));
  std::srand(seed);
  mesh.vertices += 0.002f * Vertices::Random(mesh.vertex_count(), 3);  // no tied kNN distances
  return mesh;
}

/// Both implementations on one pair: the networks' outputs, then rig and transfer end to end.
/// Prints the largest difference of each kind (the numbers docs/startup.md reports).
void expect_equal(PoseNetworks& torch_networks, ForwardNetworks& forward, const Mesh& source, const Mesh& reference) {
  std::vector<float> differences;
  const auto max_difference = [&differences](const auto& a, const auto& b) { return differences.emplace_back(skinpose::max_difference(a, b)); };
  const NetworkMesh s = prepare_network_mesh(source, forward.config(), "source");
  const NetworkMesh r = prepare_network_mesh(reference, forward.config(), "reference");
  const NetworkRig torch_rig = run_rigging_net(torch_networks, s), forward_rig = run_rigging_net(forward, s);
  EXPECT_LE(max_difference(forward_rig.weights, torch_rig.weights), kTolerance);
  EXPECT_LE(max_difference(forward_rig.joints, torch_rig.joints), kTolerance);
  const NetworkRig reference_rig = run_rigging_net(torch_networks, r);
  const Vertices torch_posed = torch_networks.transfer(s.input, torch_rig, {&r.input}, {reference_rig}).front();
  const Vertices forward_posed = forward.transfer(s.input, torch_rig, {&r.input}, {reference_rig}).front();
  EXPECT_LE(max_difference(forward_posed, torch_posed), kTolerance);

  const PoseTransferResult torch_result = transfer_pose(torch_networks, source, reference);
  const PoseTransferResult forward_result = transfer_pose(forward, source, reference);
  EXPECT_LE(max_difference(forward_result.posed.vertices, torch_result.posed.vertices), kTolerance);
  EXPECT_LE(max_difference(dense_weights(forward_result.source_rig), dense_weights(torch_result.source_rig)), kTolerance);
  EXPECT_LE(max_difference(forward_result.reference_rig.joints, torch_result.reference_rig.joints), kTolerance);
  const Rig torch_full = predict_rig(torch_networks, source, "source", {}, kDefaultWeightDiffusion);
  const Rig forward_full = predict_rig(forward, source, "source", {}, kDefaultWeightDiffusion);
  EXPECT_LE(max_difference(dense_weights(forward_full), dense_weights(torch_full)), kTolerance);
  EXPECT_LE(max_difference(forward_full.joints, torch_full.joints), kTolerance);
  std::cout << fmt::format("{} -> {} vertices: largest differences (rig weights, joints, transfer; pipeline posed, weights, reference joints; rig weights, joints) {:.2g}\n",
                           source.vertex_count(), reference.vertex_count(), fmt::join(differences, " "));
}

class ForwardNetworksOnTinyModels : public ::testing::TestWithParam<std::string> {};

TEST_P(ForwardNetworksOnTinyModels, EqualLibTorch) {
  torch::manual_seed(11);
  NetworkConfig config = test::tiny_network();
  config.network_vertices = 400;
  config.transfer_prior = GetParam();
  SkinposeModel model(config);
  ForwardNetworks forward(model_file(model), "tiny");
  TorchNetworks torch_networks(model);
  expect_equal(torch_networks, forward, body_like(3, 2.0f, 0.0f, 1), body_like(3, 1.8f, 0.3f, 2));
  expect_equal(torch_networks, forward, body_like(4, 2.2f, -0.2f, 3), body_like(2, 2.0f, 0.1f, 4));  // 2562 and 162 vertices
}

INSTANTIATE_TEST_SUITE_P(Priors, ForwardNetworksOnTinyModels, ::testing::Values("source", "skeleton_lbs"));

TEST(ForwardNetworks, AMissingOrMisshapenParameterIsAnError) {
  torch::manual_seed(0);
  SkinposeModel model(test::tiny_network());
  ModelFile file = model_file(model);
  file.parameters.back().second.shape = {7};
  EXPECT_THROW(ForwardNetworks(file, "bad.pt"), InvalidInputError);
  file.parameters.pop_back();
  try {
    ForwardNetworks(file, "short.pt");
    ADD_FAILURE() << "loaded";
  } catch (const InvalidInputError& error) {
    EXPECT_EQ(std::string(error.what()).rfind("short.pt: no parameter transfer.decoder3.bias", 0), 0u) << error.what();
  }
}

TEST(ForwardNetworks, EqualLibTorchOnTheShippedModel) {
  ASSERT_TRUE(std::filesystem::exists(SKINPOSE_DEFAULT_MODEL)) << "the shipped model is missing: " << SKINPOSE_DEFAULT_MODEL;
  const ModelFile file = read_model_file(SKINPOSE_DEFAULT_MODEL);
  ForwardNetworks forward(file, SKINPOSE_DEFAULT_MODEL);
  TorchNetworks torch_networks(model_from_file(file, SKINPOSE_DEFAULT_MODEL));
  expect_equal(torch_networks, forward, body_like(5, 3.0f, 0.0f, 5), body_like(4, 2.8f, 0.4f, 6));
  if (!test::has_makehuman_data()) GTEST_SKIP() << "MakeHuman data not found at " << test::makehuman_directory() << ": procedural meshes only";
  for (const int vertices : {2000, 1000, 0}) {  // 0: MakeHuman's full 13380
    const PairGenerator generator(std::shared_ptr<const BodyModel>(open_body_model("makehuman:" + test::makehuman_directory().string(), vertices)));
    const TrainingPair pair = generator.generate(17, static_cast<std::uint64_t>(vertices));
    SCOPED_TRACE(vertices);
    expect_equal(torch_networks, forward, pair.source, pair.reference);
  }
}

}  // namespace
}  // namespace skinpose
