#include "skinpose/mesh/simplify.h"

#include <algorithm>

#include <gtest/gtest.h>

#include "skinpose/mesh/geometry.h"
#include "skinpose/mesh/topology.h"
#include "support/test_meshes.h"

namespace skinpose {
namespace {

TEST(Simplify, KeepsASubsetOfVerticesNearTheTarget) {
  const Mesh sphere = test::icosphere(4);  // 2562 vertices
  const SimplifiedMesh simplified = simplify_to_vertex_count(sphere, 500);
  EXPECT_NEAR(simplified.mesh.vertex_count(), 500, 10);
  ASSERT_EQ(simplified.kept_vertices.size(), static_cast<std::size_t>(simplified.mesh.vertex_count()));
  for (std::size_t i = 0; i < simplified.kept_vertices.size(); ++i) {
    if (i > 0) {
      EXPECT_LT(simplified.kept_vertices[i - 1], simplified.kept_vertices[i]);
    }
    EXPECT_EQ(simplified.mesh.vertices.row(static_cast<Eigen::Index>(i)), sphere.vertices.row(simplified.kept_vertices[i]));
  }
  EXPECT_EQ(edge_incidence(simplified.mesh.triangles).boundary_edges, 0);  // still closed
  EXPECT_NEAR(surface_area(simplified.mesh), surface_area(sphere), 0.02 * surface_area(sphere));
}

TEST(Simplify, SmallMeshComesBackWhole) {
  const Mesh cube = test::cube();
  const SimplifiedMesh simplified = simplify_to_vertex_count(cube, 100);
  EXPECT_EQ(simplified.mesh.vertex_count(), 8);
  EXPECT_EQ(simplified.mesh.triangles, cube.triangles);
}

TEST(Simplify, FarthestPointSamplingCoversACloudEvenly) {
  Mesh cloud = test::grid(40, 40);  // 1681 points, spacing 0.025
  cloud.triangles.resize(0, 3);
  const SimplifiedMesh sampled = sample_point_cloud(cloud, 100);
  ASSERT_EQ(sampled.kept_vertices.size(), 100u);
  EXPECT_TRUE(std::is_sorted(sampled.kept_vertices.begin(), sampled.kept_vertices.end()));
  EXPECT_EQ(sampled.mesh.triangle_count(), 0);
  // Every point of the square lies near a sample: 100 even samples are 0.1 apart, so no
  // point is farther than about 0.1 from one (a random subset leaves holes twice as wide).
  for (int v = 0; v < cloud.vertex_count(); ++v) {
    EXPECT_LT((sampled.mesh.vertices.rowwise() - cloud.vertices.row(v)).rowwise().norm().minCoeff(), 0.1f) << v;
  }
  EXPECT_EQ(sample_point_cloud(cloud, 5000).kept_vertices.size(), 1681u);
}

}  // namespace
}  // namespace skinpose
