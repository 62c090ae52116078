#include <torch/torch.h>

#include <gtest/gtest.h>

#include "skinpose/nn/edge_conv.h"
#include "skinpose/nn/gather_max.h"
#include "skinpose/nn/gk_edge_conv.h"
#include "skinpose/nn/knn.h"
#include "skinpose/nn/mesh_topology.h"
#include "skinpose/forward/network_config.h"
#include "skinpose/nn/skeleton_edge_conv.h"
#include "skinpose/nn/skinning_pool.h"
#include "skinpose/nn/sparse_softmax.h"
#include "support/test_meshes.h"

namespace skinpose {
namespace {

TEST(SparseSoftmax, KeepsTopKAndNormalises) {
  const torch::Tensor a = torch::tensor({{1.0, 3.0, 2.0, -1.0, 0.5, 2.5}});
  const torch::Tensor w = sparse_softmax(a, 3);
  const double z = std::exp(3.0) + std::exp(2.5) + std::exp(2.0);
  EXPECT_NEAR(w[0][1].item<double>(), std::exp(3.0) / z, 1e-6);
  EXPECT_NEAR(w[0][5].item<double>(), std::exp(2.5) / z, 1e-6);
  EXPECT_NEAR(w[0][2].item<double>(), std::exp(2.0) / z, 1e-6);
  EXPECT_EQ(w[0][0].item<double>(), 0.0);
  EXPECT_EQ(w[0][3].item<double>(), 0.0);
  EXPECT_NEAR(w.sum().item<double>(), 1.0, 1e-6);
}

TEST(SparseSoftmax, GradientMatchesFiniteDifferencesAndIsZeroOutsideTopK) {
  torch::manual_seed(3);
  const torch::Tensor a = torch::randn({2, 7}, torch::dtype(torch::kDouble).requires_grad(true));
  const torch::Tensor probe = torch::randn({2, 7}, torch::kDouble);
  (sparse_softmax(a, 4) * probe).sum().backward();
  const torch::Tensor analytic = a.grad().clone();
  const torch::Tensor top = std::get<1>(a.detach().topk(4, -1));
  const double h = 1e-6;
  for (int r = 0; r < 2; ++r) {
    for (int c = 0; c < 7; ++c) {
      torch::Tensor plus = a.detach().clone(), minus = a.detach().clone();
      plus[r][c] += h;
      minus[r][c] -= h;
      const double numeric = ((sparse_softmax(plus, 4) * probe).sum() - (sparse_softmax(minus, 4) * probe).sum()).item<double>() / (2 * h);
      EXPECT_NEAR(analytic[r][c].item<double>(), numeric, 1e-6) << r << "," << c;
      const bool in_top = (top[r] == c).any().item<bool>();
      if (!in_top) {
        EXPECT_EQ(analytic[r][c].item<double>(), 0.0);
      }
    }
  }
}

TEST(SparseSoftmax, AtGivenIndicesKeepsThoseEvenWhereTheyAreNotTheLargest) {
  // The GT-index variant: the support is the ground truth's, the values the network's.
  const torch::Tensor a = torch::tensor({{1.0, 3.0, 2.0, -1.0}}, torch::dtype(torch::kDouble).requires_grad(true));
  const torch::Tensor indices = torch::tensor({{3, 0}}, torch::kLong);
  const torch::Tensor w = sparse_softmax_at(a, indices);
  const double z = std::exp(-1.0) + std::exp(1.0);
  EXPECT_NEAR(w[0][0].item<double>(), std::exp(1.0) / z, 1e-9);
  EXPECT_NEAR(w[0][3].item<double>(), std::exp(-1.0) / z, 1e-9);
  EXPECT_EQ(w[0][1].item<double>(), 0.0);
  w[0][0].backward();
  EXPECT_EQ(a.grad()[0][1].item<double>(), 0.0);  // no gradient off the given support
  EXPECT_NE(a.grad()[0][3].item<double>(), 0.0);
  // With the row's own top k, it is sparse_softmax.
  EXPECT_TRUE(torch::allclose(sparse_softmax_at(a.detach(), std::get<1>(a.detach().topk(2, -1))), sparse_softmax(a.detach(), 2)));
}

TEST(SkinningPool, IsTheWeightedMeanAndUnpoolBlends) {
  // 3 vertices, 2 joints.
  const torch::Tensor w = torch::tensor({{{1.0f, 0.0f}, {0.5f, 0.5f}, {0.0f, 1.0f}}});
  const torch::Tensor f = torch::tensor({{{2.0f}, {4.0f}, {10.0f}}});
  const torch::Tensor pooled = skinning_pool(w, f);
  EXPECT_NEAR(pooled[0][0][0].item<float>(), (2 + 0.5f * 4) / 1.5f, 1e-6f);
  EXPECT_NEAR(pooled[0][1][0].item<float>(), (0.5f * 4 + 10) / 1.5f, 1e-6f);
  const torch::Tensor t = torch::tensor({{{1.0f}, {3.0f}}});
  const torch::Tensor unpooled = skinning_unpool(w, t);
  EXPECT_NEAR(unpooled[0][1][0].item<float>(), 2.0f, 1e-6f);
  EXPECT_NEAR(unpooled[0][2][0].item<float>(), 3.0f, 1e-6f);
}

TEST(Knn, FindsTheNearestPointsIncludingItself) {
  const torch::Tensor points = torch::tensor({{{0.0f, 0.0f}, {1.0f, 0.0f}, {5.0f, 0.0f}, {1.2f, 0.0f}}});
  const torch::Tensor nearest = knn_indices(points, 2);
  EXPECT_EQ(nearest[0][0][0].item<int64_t>(), 0);
  EXPECT_EQ(nearest[0][0][1].item<int64_t>(), 1);
  EXPECT_EQ(nearest[0][2][1].item<int64_t>(), 3);
  EXPECT_EQ(nearest[0][3][1].item<int64_t>(), 1);
}

/// Squared distances from each point to its chosen neighbours, sorted: equal for two
/// correct kNN even where near-ties are broken differently.
torch::Tensor neighbour_distances(const torch::Tensor& points, const torch::Tensor& indices) {
  const int64_t b = points.size(0), v = points.size(1), k = indices.size(2), c = points.size(2);
  const torch::Tensor gathered = points.gather(1, indices.reshape({b, v * k, 1}).expand({b, v * k, c})).reshape({b, v, k, c});
  return std::get<0>((gathered - points.unsqueeze(2)).pow(2).sum(-1).sort(-1));
}

TEST(Knn, FastSelectionAgreesWithTopK) {
  torch::manual_seed(3);
  for (const auto& shape : std::vector<std::vector<int64_t>>{{2, 700, 64}, {1, 300, 3}, {1, 10, 4}}) {
    const torch::Tensor points = torch::randn(shape);
    const torch::Tensor fast = knn_indices(points, 16);
    const torch::Tensor reference = knn_indices_reference(points, 16);
    ASSERT_EQ(fast.sizes(), reference.sizes());
    EXPECT_TRUE(torch::allclose(neighbour_distances(points, fast), neighbour_distances(points, reference), 1e-4, 1e-4));
    EXPECT_TRUE(fast.select(2, 0).equal(torch::arange(shape[1]).unsqueeze(0).expand({shape[0], shape[1]})));  // nearest first: itself
  }
}

TEST(Knn, DuplicatePointsGiveValidIndices) {
  const torch::Tensor points = torch::zeros({1, 5, 3});
  const torch::Tensor nearest = knn_indices(points, 3);
  EXPECT_TRUE(std::get<0>(nearest.min(-1)).ge(0).all().item<bool>());
  EXPECT_TRUE(std::get<0>(nearest.max(-1)).lt(5).all().item<bool>());
  EXPECT_TRUE(nearest[0][2].equal(torch::tensor({0, 1, 2}, torch::kLong)));  // earliest among equals
}

TEST(EdgeConv, DecomposedFormEqualsThePerEdgeMlp) {
  torch::manual_seed(1);
  EdgeConv conv(5, 7);
  const torch::Tensor x = torch::randn({2, 30, 5});
  const torch::Tensor neighbors = torch::randint(0, 30, {2, 30, 6}, torch::kLong);
  EXPECT_TRUE(torch::allclose(conv->forward(x, neighbors), conv->forward_reference(x, neighbors), 1e-5, 1e-5));
  GKEdgeConv gk(5, 8, 4);
  const Mesh sphere = test::icosphere(1);
  const torch::Tensor rings = ring_neighbors(sphere.vertices, sphere.triangles).unsqueeze(0).repeat({2, 1, 1});
  const torch::Tensor y = torch::randn({2, sphere.vertex_count(), 5});
  const torch::Tensor out = gk->forward(y, rings);
  EXPECT_EQ(out.sizes(), (std::vector<int64_t>{2, sphere.vertex_count(), 8}));
  EXPECT_TRUE(torch::allclose(out, gk->forward_reference(y, rings), 1e-5, 1e-5));
}

TEST(GatherMax, EqualsGatherThenMaxWithTheSameGradient) {
  torch::manual_seed(2);
  const torch::Tensor values = torch::randn({2, 40, 6}, torch::requires_grad());
  const torch::Tensor neighbors = torch::randint(0, 40, {2, 25, 5}, torch::kLong);
  const torch::Tensor probe = torch::randn({2, 25, 6});
  const torch::Tensor fused = gather_max(values, neighbors);
  (fused * probe).sum().backward();
  const torch::Tensor fused_grad = values.grad().clone();
  values.grad().zero_();
  const torch::Tensor textbook = std::get<0>(gather_neighbors(values, neighbors).max(2));
  (textbook * probe).sum().backward();
  EXPECT_TRUE(torch::equal(fused, textbook));
  EXPECT_TRUE(torch::allclose(fused_grad, values.grad(), 1e-6, 1e-6));
}

TEST(MeshTopology, RingsArePaddedOneRingsAndPointCloudsUseKnn) {
  const Mesh grid = test::grid(2, 2);
  const torch::Tensor rings = ring_neighbors(grid.vertices, grid.triangles);
  EXPECT_EQ(rings.size(1), 6);  // the centre vertex has 6 neighbours
  EXPECT_EQ(rings[2][0].item<int64_t>(), 1);
  EXPECT_EQ(rings[2][1].item<int64_t>(), 5);
  EXPECT_EQ(rings[2][5].item<int64_t>(), 1);  // padded with the first neighbour
  Mesh cloud;
  cloud.vertices = grid.vertices;
  const torch::Tensor knn_rings = ring_neighbors(cloud.vertices, cloud.triangles, 3);
  EXPECT_EQ(knn_rings.size(1), 3);
  EXPECT_NE(knn_rings[0][0].item<int64_t>(), 0);  // itself excluded
  EXPECT_EQ(edge_tensor(grid.triangles).size(0), 16);
}

TEST(SkeletonEdgeConv, NeighboursAreParentAndChildren) {
  const NetworkConfig config = NetworkConfig::standard();
  const torch::Tensor neighbors = skeleton_neighbors(config.skeleton.joint_parents());
  EXPECT_EQ(neighbors.size(0), 24);
  EXPECT_EQ(neighbors.size(1), 4);  // spine3: spine2, neck, both collars
  EXPECT_EQ(neighbors[9][0].item<int64_t>(), 6);
  EXPECT_EQ(neighbors[0][0].item<int64_t>(), 1);
  EXPECT_EQ(neighbors[22][0].item<int64_t>(), 20);  // a leaf: only its parent
  EXPECT_EQ(neighbors[22][3].item<int64_t>(), 20);
  SkeletonEdgeConv conv(6, 9, config.skeleton.joint_parents());
  EXPECT_EQ(conv->forward(torch::randn({3, 24, 6})).sizes(), (std::vector<int64_t>{3, 24, 9}));
}

}  // namespace
}  // namespace skinpose
