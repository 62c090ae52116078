// The mesh core on real data: MakeHuman's base mesh (kept in ../shared, never in the repo).
#include <cstdlib>

#include <gtest/gtest.h>

#include "skinpose/mesh/mesh_info.h"
#include "skinpose/mesh/obj_io.h"
#include "skinpose/mesh/topology.h"

namespace skinpose {
namespace {

std::filesystem::path makehuman_base_mesh() {
  const char* from_environment = std::getenv("SKINPOSE_MAKEHUMAN");
  const std::filesystem::path root = from_environment ? from_environment : SKINPOSE_DEFAULT_MAKEHUMAN;
  return root / "mesh" / "base.obj";
}

TEST(MakeHumanMesh, BaseMeshReadsWithVertexOrderAndBodyIsClosedGenusZero) {
  const auto path = makehuman_base_mesh();
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "MakeHuman data not found at " << path << " (set SKINPOSE_MAKEHUMAN)";
  const Mesh mesh = read_obj(path);
  EXPECT_EQ(mesh.vertex_count(), 19158);
  EXPECT_EQ(mesh.triangle_count(), 2 * 18486);  // all quads
  EXPECT_EQ(mesh.texcoords.rows(), 21334);
  // The body is the first 13378 quads and uses exactly vertices 0..13379 (its README).
  const Triangles body = mesh.triangles.topRows(2 * 13378);
  EXPECT_EQ(body.minCoeff(), 0);
  EXPECT_EQ(body.maxCoeff(), 13379);
  const EdgeIncidence incidence = edge_incidence(body);
  EXPECT_EQ(incidence.boundary_edges, 0);
  EXPECT_EQ(incidence.non_manifold_edges, 0);
  EXPECT_EQ(euler_characteristic(body), 2);
  EXPECT_EQ(connected_components(13380, body).count, 1);
}

}  // namespace
}  // namespace skinpose
