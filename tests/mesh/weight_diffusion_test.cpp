#include "skinpose/mesh/weight_diffusion.h"

#include <gtest/gtest.h>

#include "skinpose/util/error.h"
#include "support/test_meshes.h"

namespace skinpose {
namespace {

/// Two-joint weights on a strip of quads: joint 0 left of x = 0.5, joint 1 right, a hard step.
VertexValues step_weights(const Mesh& mesh) {
  VertexValues weights = VertexValues::Zero(mesh.vertex_count(), 2);
  for (int v = 0; v < mesh.vertex_count(); ++v) weights(v, mesh.vertices(v, 0) < 0.5f ? 0 : 1) = 1.0f;
  return weights;
}

TEST(WeightDiffusion, ZeroLambdaReturnsTheValues) {
  const Mesh mesh = test::grid(8, 2);
  const VertexValues weights = step_weights(mesh);
  EXPECT_EQ(diffuse_vertex_values(weights, mesh.triangles, 0.0f), weights);
}

TEST(WeightDiffusion, SmoothsTheStepAndKeepsRowSums) {
  const Mesh mesh = test::grid(8, 2);
  const VertexValues weights = step_weights(mesh);
  const VertexValues diffused = diffuse_vertex_values(weights, mesh.triangles, 2.0f);
  for (int v = 0; v < mesh.vertex_count(); ++v) EXPECT_NEAR(diffused.row(v).sum(), 1.0f, 1e-5f);
  // The jump between neighbours across the step shrinks; far from it the values stay near.
  float largest_jump = 0.0f;
  for (int f = 0; f < mesh.triangles.rows(); ++f) {
    for (int c = 0; c < 3; ++c) {
      const int a = mesh.triangles(f, c), b = mesh.triangles(f, (c + 1) % 3);
      largest_jump = std::max(largest_jump, std::abs(diffused(a, 0) - diffused(b, 0)));
    }
  }
  EXPECT_LT(largest_jump, 0.6f);  // the step was 1
  EXPECT_GT(diffused.minCoeff(), 0.0f);  // a heat step is positive: no negative weights
  for (int v = 0; v < mesh.vertex_count(); ++v) {
    if (mesh.vertices(v, 0) == 0.0f) {
      EXPECT_GT(diffused(v, 0), 0.7f);  // four columns from the step: still mostly joint 0
    }
  }
  const VertexValues stronger = diffuse_vertex_values(weights, mesh.triangles, 20.0f);
  float stronger_jump = 0.0f;
  for (int f = 0; f < mesh.triangles.rows(); ++f) {
    for (int c = 0; c < 3; ++c) stronger_jump = std::max(stronger_jump, std::abs(stronger(mesh.triangles(f, c), 0) - stronger(mesh.triangles(f, (c + 1) % 3), 0)));
  }
  EXPECT_LT(stronger_jump, largest_jump);
}

TEST(WeightDiffusion, IsolatedVerticesKeepTheirValuesAndBadInputIsAnError) {
  Mesh mesh = test::grid(2, 2);
  VertexValues weights = step_weights(mesh);
  weights.conservativeResize(weights.rows() + 1, Eigen::NoChange);
  weights.row(weights.rows() - 1) << 0.25f, 0.75f;  // a vertex no triangle uses
  const VertexValues diffused = diffuse_vertex_values(weights, mesh.triangles, 5.0f);
  EXPECT_NEAR(diffused(weights.rows() - 1, 0), 0.25f, 1e-6f);
  EXPECT_NEAR(diffused(weights.rows() - 1, 1), 0.75f, 1e-6f);
  EXPECT_THROW(diffuse_vertex_values(weights, mesh.triangles, -1.0f), InvalidInputError);
  EXPECT_THROW(diffuse_vertex_values(weights.topRows(3), mesh.triangles, 1.0f), InvalidInputError);
}

}  // namespace
}  // namespace skinpose
