#include "skinpose/mesh/topology.h"

#include <gtest/gtest.h>

#include "support/test_meshes.h"

namespace skinpose {
namespace {

TEST(UniqueEdges, IcosahedronHasThirtySortedEdges) {
  const Mesh mesh = test::icosphere(0);
  const Edges edges = unique_edges(mesh.triangles);
  ASSERT_EQ(edges.rows(), 30);
  for (Eigen::Index e = 0; e < edges.rows(); ++e) {
    EXPECT_LT(edges(e, 0), edges(e, 1));
    if (e > 0) {
      EXPECT_TRUE(edges(e - 1, 0) < edges(e, 0) || (edges(e - 1, 0) == edges(e, 0) && edges(e - 1, 1) < edges(e, 1)));
    }
  }
}

TEST(UniqueEdges, SubdividedIcosphereCountsMatchFormula) {
  for (int s = 0; s <= 3; ++s) {
    const Mesh mesh = test::icosphere(s);
    const int scale = 1 << (2 * s);
    EXPECT_EQ(mesh.vertex_count(), 10 * scale + 2);
    EXPECT_EQ(mesh.triangle_count(), 20 * scale);
    EXPECT_EQ(unique_edges(mesh.triangles).rows(), 30 * scale);
    EXPECT_EQ(euler_characteristic(mesh.triangles), 2);
  }
}

TEST(VertexRings, IcosphereDegreesAreFiveAndSix) {
  const Mesh mesh = test::icosphere(1);
  const VertexRings rings = vertex_rings(mesh.vertex_count(), mesh.triangles);
  ASSERT_EQ(rings.offsets.size(), 43u);
  EXPECT_EQ(rings.neighbors.size(), 240u);
  int fives = 0, sixes = 0;
  for (int v = 0; v < mesh.vertex_count(); ++v) {
    fives += rings.degree(v) == 5;
    sixes += rings.degree(v) == 6;
    for (int k = rings.offsets[v] + 1; k < rings.offsets[v + 1]; ++k) EXPECT_LT(rings.neighbors[k - 1], rings.neighbors[k]);
  }
  EXPECT_EQ(fives, 12);  // the original icosahedron corners
  EXPECT_EQ(sixes, 30);  // the edge midpoints
}

TEST(VertexRings, GridRingsMatchHandCount) {
  // 2 x 2 quads, diagonals (i,j)-(i+1,j+1); vertex index j*3+i.
  const Mesh mesh = test::grid(2, 2);
  const VertexRings rings = vertex_rings(mesh.vertex_count(), mesh.triangles);
  const auto ring = [&](int v) { return std::vector<int>(rings.neighbors.begin() + rings.offsets[v], rings.neighbors.begin() + rings.offsets[v + 1]); };
  EXPECT_EQ(ring(0), (std::vector<int>{1, 3, 4}));
  EXPECT_EQ(ring(2), (std::vector<int>{1, 5}));
  EXPECT_EQ(ring(4), (std::vector<int>{0, 1, 3, 5, 7, 8}));
  EXPECT_EQ(ring(6), (std::vector<int>{3, 7}));
  EXPECT_EQ(ring(8), (std::vector<int>{4, 5, 7}));
}

TEST(EdgeIncidence, GridHasBoundaryAroundItsRim) {
  const Mesh mesh = test::grid(4, 3);
  const EdgeIncidence incidence = edge_incidence(mesh.triangles);
  EXPECT_EQ(incidence.edge_count, 4 * 4 + 3 * 5 + 4 * 3);
  EXPECT_EQ(incidence.boundary_edges, 2 * (4 + 3));
  EXPECT_EQ(incidence.non_manifold_edges, 0);
  EXPECT_EQ(euler_characteristic(mesh.triangles), 1);
}

TEST(EdgeIncidence, CubeWithHoleHasFourBoundaryEdges) {
  const Mesh closed = test::cube();
  EXPECT_EQ(edge_incidence(closed.triangles).boundary_edges, 0);
  EXPECT_EQ(edge_incidence(closed.triangles).edge_count, 18);
  EXPECT_EQ(euler_characteristic(closed.triangles), 2);
  const Mesh open = test::cube(/*open_top=*/true);
  const EdgeIncidence incidence = edge_incidence(open.triangles);
  EXPECT_EQ(incidence.edge_count, 17);  // the removed face's diagonal is gone
  EXPECT_EQ(incidence.boundary_edges, 4);
  EXPECT_EQ(euler_characteristic(open.triangles), 1);  // a disc
}

TEST(EdgeIncidence, ThreeTrianglesOnOneEdgeAreNonManifold) {
  Mesh mesh;
  mesh.vertices.resize(5, 3);
  mesh.vertices << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1;
  mesh.triangles.resize(3, 3);
  mesh.triangles << 0, 1, 2, 1, 0, 3, 0, 1, 4;
  const EdgeIncidence incidence = edge_incidence(mesh.triangles);
  EXPECT_EQ(incidence.non_manifold_edges, 1);
  EXPECT_EQ(incidence.boundary_edges, 6);
}

TEST(ConnectedComponents, TwoTetrahedraAreTwoComponents) {
  const Mesh mesh = test::two_tetrahedra();
  const Components components = connected_components(mesh.vertex_count(), mesh.triangles);
  EXPECT_EQ(components.count, 2);
  EXPECT_EQ(components.isolated_vertices, 0);
  EXPECT_EQ(components.labels, (std::vector<std::int32_t>{0, 0, 0, 0, 1, 1, 1, 1}));
  EXPECT_EQ(euler_characteristic(mesh.triangles), 4);
}

TEST(ConnectedComponents, UnreferencedVerticesAreIsolated) {
  Mesh mesh = test::cube();
  mesh.vertices.conservativeResize(10, 3);
  mesh.vertices.row(8) << 3, 3, 3;
  mesh.vertices.row(9) << 4, 4, 4;
  const Components components = connected_components(mesh.vertex_count(), mesh.triangles);
  EXPECT_EQ(components.count, 3);
  EXPECT_EQ(components.isolated_vertices, 2);
  EXPECT_EQ(components.labels[9], 2);
}

}  // namespace
}  // namespace skinpose
