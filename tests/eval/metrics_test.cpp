#include "skinpose/eval/metrics.h"

#include <gtest/gtest.h>

#include "skinpose/util/error.h"
#include "support/test_meshes.h"

namespace skinpose {
namespace {

TEST(Metrics, PmdIsTheMeanSquaredCoordinateErrorAfterCentring) {
  const Mesh mesh = test::cube();
  Vertices moved = mesh.vertices;
  moved.col(0).array() += 5.0f;                    // a translation: centring removes it
  EXPECT_NEAR(point_mean_squared_distance(moved, mesh.vertices), 0.0, 1e-12);
  moved.row(0) += Eigen::RowVector3f(0, 0, -0.3f);  // vertex 0 = (0,0,0) → (5,0,−0.3): bbox grows in −z
  // The bbox centre shifts by −0.15 in z: vertex 0 is off by 0.15, the 7 others by 0.15 too.
  EXPECT_NEAR(point_mean_squared_distance(moved, mesh.vertices), 8 * 0.15 * 0.15 / 24.0, 1e-7);
  EXPECT_NEAR(max_vertex_distance(moved, mesh.vertices), 0.15, 1e-6);
}

TEST(Metrics, EdgeLengthErrorAveragesOverUniqueEdges) {
  const Mesh mesh = test::grid(1, 1);  // 4 vertices, 5 edges
  Vertices stretched = mesh.vertices;
  stretched.col(0) *= 2.0f;  // horizontal edges 1 → 2; the diagonal √2 → √5; verticals unchanged
  const double diagonal = std::sqrt(5.0) - std::sqrt(2.0);
  EXPECT_NEAR(edge_length_error(stretched, mesh.vertices, mesh.triangles), (2 * 1.0 + diagonal * diagonal) / 5.0, 1e-6);
}

TEST(Metrics, TornEdgesCountLengthsOffByMoreThanTwice) {
  const Mesh mesh = test::grid(1, 1);  // 5 edges: 2 horizontal (1), 2 vertical (1), the diagonal (√2)
  Vertices stretched = mesh.vertices;
  stretched.col(0) *= 2.5f;  // horizontals 1 → 2.5 (torn), diagonal √2 → √7.25 (1.9×, not torn)
  EXPECT_NEAR(torn_edge_fraction(stretched, mesh.vertices, mesh.triangles), 2.0 / 5.0, 1e-12);
  Vertices squashed = mesh.vertices;
  squashed.col(1) *= 0.4f;  // verticals 1 → 0.4: shorter by more than 2× is torn too
  EXPECT_NEAR(torn_edge_fraction(squashed, mesh.vertices, mesh.triangles), 2.0 / 5.0, 1e-12);
  EXPECT_EQ(torn_edge_fraction(mesh.vertices, mesh.vertices, mesh.triangles), 0.0);
  EXPECT_NEAR(torn_edge_fraction(stretched, mesh.vertices, mesh.triangles, /*ratio=*/3.0), 0.0, 1e-12);
}

TEST(Metrics, ChamferIgnoresVertexOrder) {
  const Mesh mesh = test::icosphere(1);
  const Vertices reversed = mesh.vertices.colwise().reverse();
  EXPECT_NEAR(chamfer_distance(reversed, mesh.vertices), 0.0, 1e-12);
  EXPECT_GT(point_mean_squared_distance(reversed, mesh.vertices), 0.1);
  // Two points against one: 0.5² one way (mean of 0.25 and 0.25) and 0.25 back.
  Vertices two(2, 3), one(1, 3);
  two << -0.5f, 0, 0, 0.5f, 0, 0;
  one << 0, 0, 0;
  EXPECT_NEAR(chamfer_distance(two, one), 0.25 + 0.25, 1e-7);
}

TEST(Metrics, ChamferEqualsBruteForceOnScatteredPoints) {
  // Two clouds of different sizes and spreads; the grid search must match brute force.
  Vertices a(700, 3), b(400, 3);
  std::uint64_t state = 12345;
  auto next = [&] { state = state * 6364136223846793005ull + 1442695040888963407ull; return static_cast<float>(state >> 40) / static_cast<float>(1 << 24); };
  for (Eigen::Index i = 0; i < a.rows(); ++i) a.row(i) << next(), 2 * next(), 0.1f * next();
  for (Eigen::Index i = 0; i < b.rows(); ++i) b.row(i) << 3 * next() - 1, next(), next();
  auto brute = [](const Vertices& from, const Vertices& to) {
    double sum = 0;
    for (Eigen::Index i = 0; i < from.rows(); ++i) sum += (to.rowwise() - from.row(i)).rowwise().squaredNorm().minCoeff();
    return sum / static_cast<double>(from.rows());
  };
  const Vertices ca = bbox_centred(a), cb = bbox_centred(b);
  EXPECT_NEAR(chamfer_distance(a, b), brute(ca, cb) + brute(cb, ca), 1e-9);
}

TEST(Metrics, RigErrors) {
  JointPositions a(2, 3), b(2, 3);
  a << 0, 0, 0, 1, 0, 0;
  b << 0, 3, 4, 1, 0, 0;
  EXPECT_NEAR(mean_joint_error(a, b), 2.5, 1e-6);

  Rig predicted, truth;
  predicted.joint_names = truth.joint_names = {"a", "b", "c"};
  predicted.joint_parents = truth.joint_parents = {-1, 0, 0};
  predicted.vertex_joints = (JointIndices(2, 2) << 0, 1, 2, 0).finished();
  predicted.vertex_weights = (JointWeights(2, 2) << 0.5f, 0.5f, 1, 0).finished();
  truth.vertex_joints = (JointIndices(2, 1) << 0, 1).finished();
  truth.vertex_weights = (JointWeights(2, 1) << 1, 1).finished();
  // vertex 0: |0.5−1| + |0.5−0| = 1; vertex 1: |1−0| (joint 2) + |0−1| (joint 1) = 2.
  EXPECT_NEAR(skinning_weight_l1(predicted, truth), 1.5, 1e-6);
}

TEST(Metrics, MismatchedMeshesAreErrors) {
  EXPECT_THROW(point_mean_squared_distance(Vertices::Zero(3, 3), Vertices::Zero(4, 3)), InvalidInputError);
  EXPECT_THROW(chamfer_distance(Vertices(0, 3), Vertices::Zero(4, 3)), InvalidInputError);
}

TEST(Metrics, TheMedianIsTheMiddleValueOrTheMeanOfTheTwoMiddleOnes) {
  EXPECT_DOUBLE_EQ(median({5, 1, 3}), 3.0);
  EXPECT_DOUBLE_EQ(median({4, 1, 3, 100}), 3.5);  // one failure does not move it far
  EXPECT_DOUBLE_EQ(median({}), 0.0);
}

}  // namespace
}  // namespace skinpose
