#include "skinpose/infer/unposed_fallback.h"

#include <gtest/gtest.h>

namespace skinpose {
namespace {

Vertices grid(float step, int n) {
  Vertices points(n * n, 3);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) points.row(i * n + j) << step * static_cast<float>(i), step * static_cast<float>(j), 0.0f;
  }
  return points;
}

TEST(UnposedFallback, DistanceIgnoresWhereEachSetSitsAndSeesItsShape) {
  const Vertices a = grid(0.1f, 10);
  const Vertices moved = (a.rowwise() + Eigen::RowVector3f(5, -2, 7)).eval();
  EXPECT_NEAR(centred_surface_distance(a, moved), 0.0, 1e-6);
  Vertices bent = a;
  for (Eigen::Index v = 0; v < bent.rows(); ++v) bent(v, 2) = bent(v, 0) > 0.45f ? 0.5f : 0.0f;  // half lifted
  EXPECT_GT(centred_surface_distance(a, bent), 0.1);
  EXPECT_NEAR(centred_surface_distance(a, bent), centred_surface_distance(bent, a), 1e-6);  // symmetric
}

TEST(UnposedFallback, APoseIsDroppedOnlyWhenItExplainsTheReferenceWorse) {
  const Vertices rest = grid(0.1f, 10);
  Vertices reference = rest, good = rest, wild = rest;
  for (Eigen::Index v = 0; v < rest.rows(); ++v) {
    reference(v, 2) = 0.3f * rest(v, 0);  // the reference tilts the sheet
    good(v, 2) = 0.28f * rest(v, 0);      // a pose close to it
    wild(v, 2) = 2.0f * rest(v, 1);       // a pose far from it
  }
  EXPECT_FALSE(worse_than_unposed(good, rest, reference));
  EXPECT_TRUE(worse_than_unposed(wild, rest, reference));
  EXPECT_TRUE(worse_than_unposed(good, reference, reference));  // nothing beats the reference itself
}

}  // namespace
}  // namespace skinpose
