#include "skinpose/mesh/weight_support.h"

#include <cmath>

#include <gtest/gtest.h>

#include "support/test_meshes.h"

namespace skinpose {
namespace {

/// A strip of 20 quads along x folded in two at x = 0.5, so that its two ends lie 2 cm
/// apart in space and a whole unit apart along the surface; a loose triangle beside it.
/// Joint 0 dominates the first half, joint 1 the second. The end of the second half also
/// has 0.3 of joint 0 (what a touch gives a point-based net), a vertex just before the fold
/// a true blend (0.6, 0.4), and the loose triangle (0.7, 0.3).
struct FoldedStrip {
  Mesh mesh;
  VertexValues weights;
  int far_end = -1, near_fold = -1, loose = -1;

  FoldedStrip() {
    const Mesh strip = test::grid(20, 1);
    const auto count = strip.vertex_count();
    mesh.vertices.resize(count + 3, 3);
    mesh.triangles.resize(strip.triangle_count() + 1, 3);
    mesh.triangles.topRows(strip.triangle_count()) = strip.triangles;
    mesh.triangles.bottomRows(1) << count, count + 1, count + 2;
    weights = VertexValues::Zero(count + 3, 2);
    for (int v = 0; v < count; ++v) {
      const float x = strip.vertices(v, 0), y = strip.vertices(v, 1);
      const bool second = x > 0.5f + 1e-6f;
      mesh.vertices.row(v) << (second ? 1.0f - x : x), y, second ? 0.02f : 0.0f;
      weights(v, second || x > 0.5f - 1e-6f ? 1 : 0) = 1.0f;
      if (x > 1.0f - 1e-6f && y < 1e-6f) far_end = v, weights.row(v) << 0.3f, 0.7f;
      if (std::abs(x - 0.45f) < 1e-6f && y < 1e-6f) near_fold = v, weights.row(v) << 0.6f, 0.4f;
    }
    loose = static_cast<int>(count);
    mesh.vertices.bottomRows(3) << 3.0f, 0.0f, 0.0f, 3.1f, 0.0f, 0.0f, 3.0f, 0.1f, 0.0f;
    weights.bottomRows(3).rowwise() = Eigen::RowVector2f(0.7f, 0.3f);
  }
};

TEST(WeightSupport, WeightFromAPartThatOnlyTouchesIsDropped) {
  const FoldedStrip f;
  const VertexValues kept = restrict_to_surface_support(f.weights, f.mesh, 0.1f);
  // The far end is 2 cm from the first half in space but 0.5 from it along the strip.
  EXPECT_FLOAT_EQ(kept(f.far_end, 0), 0.0f);
  EXPECT_FLOAT_EQ(kept(f.far_end, 1), 1.0f);
  // A blend one edge from the other joint's vertices is a true one: kept.
  EXPECT_FLOAT_EQ(kept(f.near_fold, 0), 0.6f);
  EXPECT_FLOAT_EQ(kept(f.near_fold, 1), 0.4f);
  // The loose triangle has no path to joint 1's vertices: as predicted.
  for (int v = f.loose; v < f.loose + 3; ++v) EXPECT_EQ(kept.row(v), f.weights.row(v));
  for (int v = 0; v < f.mesh.vertex_count(); ++v) EXPECT_NEAR(kept.row(v).sum(), 1.0f, 1e-6f);
}

TEST(WeightSupport, WeightFadesBetweenOneAndTwoRadii) {
  const FoldedStrip f;
  // Along the strip the far end is 0.45 from the fold's far side, one folded edge from the
  // fold (0.05 along, 0.02 across) and 0.05 more from joint 0's nearest vertex: at a radius
  // of 0.4 its weight of joint 0 is scaled by 2 − d/0.4.
  const float d = 0.45f + std::hypot(0.05f, 0.02f) + 0.05f;
  const VertexValues kept = restrict_to_surface_support(f.weights, f.mesh, 0.4f);
  const float scaled = 0.3f * (2.0f - d / 0.4f);
  EXPECT_NEAR(kept(f.far_end, 0), scaled / (scaled + 0.7f), 2e-3f);
}

TEST(WeightSupport, NoRadiusKeepsTheWeights) {
  const FoldedStrip f;
  EXPECT_EQ(restrict_to_surface_support(f.weights, f.mesh, 0.0f), f.weights);
}

}  // namespace
}  // namespace skinpose
