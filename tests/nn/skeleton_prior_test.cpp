#include "skinpose/nn/skeleton_prior.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include "skinpose/rig/bone_alignment.h"
#include "skinpose/forward/network_config.h"
#include "skinpose/nn/transfer_net.h"
#include "support/tiny_network.h"

namespace skinpose {
namespace {

JointPositions to_joints(const torch::Tensor& t) {
  JointPositions joints(t.size(0), 3);
  for (int j = 0; j < t.size(0); ++j) for (int c = 0; c < 3; ++c) joints(j, c) = t[j][c].item<float>();
  return joints;
}

struct Batch {
  torch::Tensor vertices, weights, source, reference;
  std::vector<int> parents = NetworkConfig::standard().skeleton.joint_parents();

  Batch() {
    torch::manual_seed(7);
    vertices = torch::randn({2, 50, 3});
    weights = torch::softmax(3 * torch::randn({2, 50, 24}), -1);
    source = torch::randn({2, 24, 3});
    reference = source + 0.4 * torch::randn({2, 24, 3});
  }
};

TEST(SkeletonPrior, EqualsTheEigenBoneAlignmentAndLbs) {
  const Batch b;
  const torch::Tensor posed = skeleton_lbs(b.vertices, b.weights, b.source, b.reference, b.parents);
  ASSERT_EQ(posed.sizes(), b.vertices.sizes());
  for (int i = 0; i < 2; ++i) {
    const Transforms transforms = bone_aligning_transforms(to_joints(b.source[i]), to_joints(b.reference[i]), b.parents);
    JointIndices joints(50, 24);
    JointWeights weights(50, 24);
    Vertices vertices(50, 3);
    for (int v = 0; v < 50; ++v) {
      for (int j = 0; j < 24; ++j) joints(v, j) = j, weights(v, j) = b.weights[i][v][j].item<float>();
      for (int c = 0; c < 3; ++c) vertices(v, c) = b.vertices[i][v][c].item<float>();
    }
    // skin_vertices computes v + Σ w (A v − v): equal to Σ w A v because the rows sum to 1.
    const Vertices expected = skin_vertices(vertices, joints, weights, transforms);
    for (int v = 0; v < 50; ++v) {
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(posed[i][v][c].item<float>(), expected(v, c), 2e-4f) << i << " " << v;
    }
  }
}

TEST(SkeletonPrior, TheSameSkeletonLeavesTheMeshInPlace) {
  const Batch b;
  const torch::Tensor posed = skeleton_lbs(b.vertices, b.weights, b.source, b.source, b.parents);
  EXPECT_LT((posed - b.vertices).abs().max().item<float>(), 1e-5f);
}

TEST(SkeletonPrior, AnUntrainedPriorNetworkStartsAtSkeletonLbs) {
  NetworkConfig config = test::tiny_network();
  config.transfer_prior = "skeleton_lbs";
  TransferNet net(config);
  const Batch b;
  TransferInput input;
  input.source_vertices = b.vertices;
  input.source_rings = torch::randint(0, 50, {2, 50, 6}, torch::kLong);
  input.source_weights = b.weights;
  input.source_joints = b.source;
  input.reference_vertices = torch::randn({2, 40, 3});
  input.reference_rings = torch::randint(0, 40, {2, 40, 6}, torch::kLong);
  input.reference_weights = torch::softmax(torch::randn({2, 40, 24}), -1);
  input.reference_joints = b.reference;
  const torch::Tensor out = net->forward(input);
  EXPECT_TRUE(torch::allclose(out, skeleton_lbs(b.vertices, b.weights, b.source, b.reference, b.parents)));
  // …and learns a correction: the decoder's last layer gets a gradient.
  out.sum().backward();
  EXPECT_GT(net->named_parameters()["decoder3.weight"].grad().abs().sum().item<float>(), 0.0f);
}

}  // namespace
}  // namespace skinpose
