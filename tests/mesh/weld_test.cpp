#include "skinpose/mesh/weld.h"

#include <gtest/gtest.h>

#include "skinpose/mesh/topology.h"
#include "support/test_meshes.h"

namespace skinpose {
namespace {

TEST(Weld, SeamSplitCubeWeldsToEightVertices) {
  const Mesh split = test::seam_split_cube();
  EXPECT_EQ(edge_incidence(split.triangles).boundary_edges, 24);  // six separate quads
  const WeldedMesh welded = weld_vertices(split);
  EXPECT_EQ(welded.mesh.vertex_count(), 8);
  EXPECT_EQ(welded.mesh.triangle_count(), 12);
  EXPECT_EQ(edge_incidence(welded.mesh.triangles).boundary_edges, 0);
  EXPECT_EQ(euler_characteristic(welded.mesh.triangles), 2);
  ASSERT_EQ(welded.original_to_welded.size(), 24u);
  EXPECT_EQ(unweld(welded.mesh.vertices, welded.original_to_welded), split.vertices);
}

TEST(Weld, ToleranceMergesNearbyButNotDistantVertices) {
  Mesh mesh = test::seam_split_cube();
  mesh.vertices(5, 0) += 1e-5f;
  EXPECT_EQ(weld_vertices(mesh, 0.0f).mesh.vertex_count(), 9);
  EXPECT_EQ(weld_vertices(mesh, 1e-4f).mesh.vertex_count(), 8);
  EXPECT_EQ(weld_vertices(mesh, 1e-4f).mesh.vertices.row(0), mesh.vertices.row(0));  // first occurrence kept
}

}  // namespace
}  // namespace skinpose
