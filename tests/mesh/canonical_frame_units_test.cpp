#include <Eigen/LU>
#include <gtest/gtest.h>

#include "skinpose/mesh/canonical_frame.h"
#include "skinpose/mesh/geometry.h"
#include "skinpose/util/error.h"
#include "support/test_meshes.h"

namespace skinpose {
namespace {

TEST(CanonicalUnits, TellsMetersCentimetersMillimetersFromAPersonsArea) {
  EXPECT_EQ(meters_per_unit_from_size(1.8, 1.75), 1.0f);           // an adult in meters
  EXPECT_EQ(meters_per_unit_from_size(0.5, 1.1), 1.0f);            // a child
  EXPECT_EQ(meters_per_unit_from_size(1.8e4, 175.0), 0.01f);       // cm
  EXPECT_EQ(meters_per_unit_from_size(1.8e4, 120.0), 0.01f);       // cm, sitting
  EXPECT_EQ(meters_per_unit_from_size(1.8e6, 1750.0), 0.001f);     // mm
  EXPECT_EQ(meters_per_unit_from_size(180.0, 17.5), 0.1f);         // MakeHuman's decimeters
  EXPECT_EQ(meters_per_unit_from_size(577.0, 17.0), 0.1f);         // a blocky figure of boxes, 17 dm tall
  EXPECT_NEAR(meters_per_unit_from_size(1e10, 1e5), std::sqrt(1.7 / 1e10), 1e-9);  // nothing fits: an adult's area
}

// Minetest's armoured player: shells over every box, a shield and a wielded item give its
// 18 dm body 6162 dm², which centimeters would fit (0.62 m², 18 cm tall); the extent says dm.
TEST(CanonicalUnits, AFigureWhoseShellsMultiplyItsAreaIsReadByItsExtent) {
  EXPECT_EQ(meters_per_unit_from_size(6162.0, 18.0), 0.1f);
  EXPECT_EQ(meters_per_unit_from_size(6162.0, 14.06), 0.1f);        // sitting
  EXPECT_EQ(meters_per_unit_from_size(6162.0e2, 180.0), 0.01f);     // in cm
  EXPECT_EQ(meters_per_unit_from_size(1.8e4, 90.0), 0.01f);         // one surface crouching (ratio 2.2): the area
  EXPECT_EQ(meters_per_unit_from_size(1.7, 8.0), 1.0f);             // a body holding a long pole: the area still tells
  EXPECT_NEAR(meters_per_unit_from_size(1e4, 4.0), 1.7 / 4.0, 1e-6);  // layered, and no unit fits its extent: 1.7 m
}

// Twelve shells, one over the other, of a 1.8 m box: 12 times its area, which decimeters
// would fit; the extent says meters, and the frame's line says why.
TEST(CanonicalUnits, ALayeredMeshIsReadByItsExtentAndTheFrameSaysSo) {
  const Mesh box = test::cube();
  Mesh shells;
  shells.vertices.resize(12 * box.vertex_count(), 3);
  shells.triangles.resize(12 * box.triangle_count(), 3);
  for (int k = 0; k < 12; ++k) {
    const float size = 1.8f * (1.0f + 0.004f * static_cast<float>(k));
    shells.vertices.middleRows(k * box.vertex_count(), box.vertex_count()) = (size * box.vertices).array() - 0.5f * size;
    shells.triangles.middleRows(k * box.triangle_count(), box.triangle_count()) = box.triangles.array() + k * box.vertex_count();
  }
  EXPECT_EQ(canonical_frame(shells, FrameOptions{}, "shells.obj").scale, 1.0f);
  EXPECT_NE(describe_frame(shells, FrameOptions{}, "shells.obj").find("1 m per unit (from the extent: the area is of layers"), std::string::npos)
      << describe_frame(shells, FrameOptions{}, "shells.obj");
  EXPECT_NE(describe_frame(box, FrameOptions{}, "box.obj").find("(from the area)"), std::string::npos);
}

TEST(CanonicalUnits, AnAnimalsAreaIsReadAgainstAnimalsAreas) {
  EXPECT_EQ(meters_per_unit_from_size(7.5, 3.2, kQuadrupedSizes), 1.0f);  // a cow in meters
  EXPECT_NE(meters_per_unit_from_size(7.5, 3.2), 1.0f);                   // as a human it would not be
  EXPECT_EQ(meters_per_unit_from_size(7.5e4, 320.0, kQuadrupedSizes), 0.01f);
  EXPECT_NEAR(meters_per_unit_from_size(0.15, 0.5, kQuadrupedSizes), std::sqrt(2.9 / 0.15), 1e-5);  // a house cat: to a dog's size
}

TEST(CanonicalUnits, TellsUnitsFromAPointCloudsHeight) {
  EXPECT_EQ(meters_per_unit_from_extent(1.75), 1.0f);
  EXPECT_EQ(meters_per_unit_from_extent(175.0), 0.01f);
  EXPECT_EQ(meters_per_unit_from_extent(1750.0), 0.001f);
  EXPECT_EQ(meters_per_unit_from_extent(17.5), 0.1f);
  EXPECT_EQ(meters_per_unit_from_extent(4.0, kQuadrupedSizes), 1.0f);  // a horse nose to tail; a person would not be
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
