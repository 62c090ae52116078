#include "skinpose/mesh/simplify.h"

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

}  // namespace
}  // namespace skinpose
