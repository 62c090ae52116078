#include "skinpose/nn/skinpose_model.h"

#include <torch/torch.h>

#include <gtest/gtest.h>

#include "skinpose/body/skeleton.h"
#include "skinpose/nn/mesh_topology.h"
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
  EXPECT_EQ(config.joint_names, skeleton_joint_name_list());
  EXPECT_EQ(config.joint_parents, skeleton_joint_parent_list());
  EXPECT_EQ(config_to_json(config_from_json(config_to_json(test::tiny_network()))), config_to_json(test::tiny_network()));
  nlohmann::json broken = config_to_json(config);
  broken["joint_parents"][3] = 7;
  EXPECT_THROW(config_from_json(broken), InvalidInputError);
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
