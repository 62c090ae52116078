#include <Eigen/LU>
#include <gtest/gtest.h>

#include "skinpose/mesh/canonical_frame.h"
#include "skinpose/mesh/geometry.h"
#include "skinpose/util/error.h"
#include "support/test_meshes.h"

namespace skinpose {
namespace {

TEST(CanonicalUnits, TellsMetersCentimetersMillimetersFromAPersonsArea) {
  EXPECT_EQ(meters_per_unit_from_area(1.8), 1.0f);           // an adult in meters
  EXPECT_EQ(meters_per_unit_from_area(0.5), 1.0f);           // a child
  EXPECT_EQ(meters_per_unit_from_area(1.8e4), 0.01f);        // cm
  EXPECT_EQ(meters_per_unit_from_area(1.8e6), 0.001f);       // mm
  EXPECT_EQ(meters_per_unit_from_area(180.0), 0.1f);         // MakeHuman's decimeters
  EXPECT_EQ(meters_per_unit_from_area(577.0), 0.1f);         // a blocky figure of boxes, 17 dm tall
  EXPECT_NEAR(meters_per_unit_from_area(1e10), std::sqrt(1.7 / 1e10), 1e-9);  // nothing fits: an adult's area
}

TEST(CanonicalUnits, AnAnimalsAreaIsReadAgainstAnimalsAreas) {
  EXPECT_EQ(meters_per_unit_from_area(7.5, kQuadrupedAreas), 1.0f);  // a cow in meters
  EXPECT_NE(meters_per_unit_from_area(7.5), 1.0f);                   // as a human it would not be
  EXPECT_EQ(meters_per_unit_from_area(7.5e4, kQuadrupedAreas), 0.01f);
  EXPECT_NEAR(meters_per_unit_from_area(0.15, kQuadrupedAreas), std::sqrt(2.9 / 0.15), 1e-5);  // a house cat: to a dog's size
}

TEST(CanonicalUnits, TellsUnitsFromAPointCloudsHeight) {
  EXPECT_EQ(meters_per_unit_from_height(1.75), 1.0f);
  EXPECT_EQ(meters_per_unit_from_height(175.0), 0.01f);
  EXPECT_EQ(meters_per_unit_from_height(1750.0), 0.001f);
  EXPECT_EQ(meters_per_unit_from_height(17.5), 0.1f);
}

TEST(CanonicalUnits, RotationToCanonicalTakesUpAndFrontWhereTheyBelong) {
  const Eigen::Matrix3f r = rotation_to_canonical(Axis::positive_z, Axis::positive_x);
  EXPECT_TRUE((r * Eigen::Vector3f::UnitZ()).isApprox(Eigen::Vector3f::UnitY()));
  EXPECT_TRUE((r * Eigen::Vector3f::UnitX()).isApprox(Eigen::Vector3f::UnitZ()));
  EXPECT_NEAR(r.determinant(), 1.0f, 1e-6f);
  EXPECT_TRUE(rotation_to_canonical(Axis::positive_z, Axis::negative_y).isApprox(rotation_to_y_up(Axis::positive_z)));
  EXPECT_THROW(rotation_to_canonical(Axis::positive_y, Axis::negative_y), InvalidInputError);
}

TEST(CanonicalUnits, AFrameRoundTripsAndMakesMeters) {
  Mesh mesh = test::icosphere(2);
  mesh.vertices *= static_cast<float>(std::sqrt(1.6e4 / surface_area(mesh)));  // 1.6 m² in cm²
  mesh.vertices.col(0).array() += 250.0f;
  FrameOptions options;
  options.up = Axis::negative_x;
  options.front = Axis::positive_z;
  const CanonicalFrame frame = canonical_frame(mesh, options, "m.obj");
  EXPECT_EQ(frame.scale, 0.01f);
  const Vertices canonical = to_canonical(frame, mesh.vertices);
  EXPECT_NEAR(bounding_box(canonical).center().norm(), 0.0f, 1e-5f);
  EXPECT_TRUE(from_canonical(frame, canonical).isApprox(mesh.vertices, 1e-6f));
  Mesh cloud = mesh;  // no area: the extent tells the units
  cloud.triangles.resize(0, 3);
  cloud.vertices.col(1) *= 1.7f / bounding_box(cloud.vertices).extent().y() * 100.0f;  // 1.7 m tall, in cm
  EXPECT_EQ(canonical_frame(cloud, FrameOptions{}, "cloud.ply").scale, 0.01f);
  cloud.vertices.setZero();
  EXPECT_THROW(canonical_frame(cloud, FrameOptions{}, "cloud.ply"), InvalidInputError);
}

}  // namespace
}  // namespace skinpose
