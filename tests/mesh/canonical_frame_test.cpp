#include "skinpose/mesh/canonical_frame.h"

#include <Eigen/LU>
#include <gtest/gtest.h>

#include "skinpose/util/error.h"
#include "support/test_meshes.h"

namespace skinpose {
namespace {

Eigen::Vector3f direction_of(Axis axis) {
  switch (axis) {
    case Axis::positive_x: return {1, 0, 0};
    case Axis::negative_x: return {-1, 0, 0};
    case Axis::positive_y: return {0, 1, 0};
    case Axis::negative_y: return {0, -1, 0};
    case Axis::positive_z: return {0, 0, 1};
    case Axis::negative_z: return {0, 0, -1};
  }
  return {};
}

class EveryAxis : public ::testing::TestWithParam<Axis> {};

TEST_P(EveryAxis, RotationIsProperAndTakesUpToY) {
  const Eigen::Matrix3f r = rotation_to_y_up(GetParam());
  EXPECT_TRUE((r * r.transpose()).isIdentity(1e-7f));
  EXPECT_FLOAT_EQ(r.determinant(), 1.0f);
  EXPECT_TRUE((r * direction_of(GetParam())).isApprox(Eigen::Vector3f(0, 1, 0)));
}

INSTANTIATE_TEST_SUITE_P(Axes, EveryAxis,
                         ::testing::Values(Axis::positive_x, Axis::negative_x, Axis::positive_y, Axis::negative_y,
                                           Axis::positive_z, Axis::negative_z));

TEST(CanonicalFrame, ZUpFrontMinusYBecomesYUpFrontPlusZ) {
  const Eigen::Matrix3f r = rotation_to_y_up(Axis::positive_z);
  EXPECT_TRUE((r * Eigen::Vector3f(0, -1, 0)).isApprox(Eigen::Vector3f(0, 0, 1)));
  EXPECT_TRUE((r * Eigen::Vector3f(1, 0, 0)).isApprox(Eigen::Vector3f(1, 0, 0)));  // left stays +X
}

TEST(CanonicalFrame, CentresOnBoundingBoxAndRoundTrips) {
  Mesh mesh = test::cube();
  mesh.vertices.col(2) = mesh.vertices.col(2) * 3.0f + Eigen::VectorXf::Constant(8, 10.0f);  // z in [10, 13]: tall in z
  const CanonicalFrame frame = canonical_frame(mesh.vertices, Axis::positive_z);
  EXPECT_TRUE(frame.center.isApprox(Eigen::Vector3f(0.5f, 0.5f, 11.5f)));
  const Vertices canonical = to_canonical(frame, mesh.vertices);
  EXPECT_FLOAT_EQ(canonical.col(1).maxCoeff(), 1.5f);  // height along +Y now
  EXPECT_FLOAT_EQ(canonical.col(1).minCoeff(), -1.5f);
  EXPECT_NEAR(canonical.colwise().maxCoeff().x() + canonical.colwise().minCoeff().x(), 0.0f, 1e-6f);
  EXPECT_TRUE(from_canonical(frame, canonical).isApprox(mesh.vertices, 1e-6f));
}

TEST(CanonicalFrame, ParsesAxisSpellings) {
  EXPECT_EQ(parse_axis("y"), Axis::positive_y);
  EXPECT_EQ(parse_axis("+Z"), Axis::positive_z);
  EXPECT_EQ(parse_axis("-x"), Axis::negative_x);
  EXPECT_THROW(parse_axis("up"), InvalidInputError);
}

}  // namespace
}  // namespace skinpose
