#include "skinpose/mesh/geometry.h"

#include <numbers>

#include <gtest/gtest.h>

#include "support/test_meshes.h"

namespace skinpose {
namespace {

TEST(SurfaceArea, UnitCubeIsSix) {
  EXPECT_DOUBLE_EQ(surface_area(test::cube()), 6.0);
  EXPECT_DOUBLE_EQ(surface_area(test::cube(/*open_top=*/true)), 5.0);
}

TEST(SurfaceArea, IcosphereApproachesTheSphere) {
  // Inscribed polyhedra approach 4π from below.
  const double coarse = surface_area(test::icosphere(2));
  const double fine = surface_area(test::icosphere(4));
  EXPECT_LT(coarse, fine);
  EXPECT_LT(fine, 4.0 * std::numbers::pi);
  EXPECT_NEAR(fine, 4.0 * std::numbers::pi, 0.02);  // 0.12% short at 5120 triangles
}

TEST(BoundingBox, CubeBounds) {
  const BoundingBox box = bounding_box(test::cube().vertices);
  EXPECT_EQ(box.lower, Eigen::Vector3f(0, 0, 0));
  EXPECT_EQ(box.upper, Eigen::Vector3f(1, 1, 1));
  EXPECT_EQ(box.center(), Eigen::Vector3f(0.5f, 0.5f, 0.5f));
  EXPECT_FLOAT_EQ(box.diagonal(), std::sqrt(3.0f));
}

TEST(DegenerateTriangles, RepeatedIndexAndCollinearAreCounted) {
  Mesh mesh = test::cube();
  mesh.vertices.conservativeResize(10, 3);
  mesh.vertices.row(8) << 0.5f, 0, 0;  // on the edge 0-1
  mesh.vertices.row(9) << 0.5f, 0.5f, 0.5f;
  mesh.triangles.conservativeResize(14, 3);
  mesh.triangles.row(12) << 0, 8, 1;  // collinear
  mesh.triangles.row(13) << 9, 9, 2;  // repeated index
  EXPECT_EQ(count_degenerate_triangles(mesh), 2);
  EXPECT_EQ(count_degenerate_triangles(test::icosphere(2)), 0);
}

}  // namespace
}  // namespace skinpose
