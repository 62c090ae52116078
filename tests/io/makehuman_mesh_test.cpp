// The mesh core on real data: MakeHuman's base mesh (kept in ../shared, never in the repo).
#include <array>
#include <cmath>
#include <cstdlib>

#include <gtest/gtest.h>

#include "skinpose/mesh/canonical_frame.h"
#include "skinpose/mesh/mesh_info.h"
#include "skinpose/mesh/orientation.h"
#include "skinpose/io/obj_io.h"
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

TEST(MakeHumanMesh, ItsOrientationIsFoundFromTheShapeWhicheverWayTheFileStandsButUpsideDown) {
  const auto path = makehuman_base_mesh();
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "MakeHuman data not found at " << path << " (set SKINPOSE_MAKEHUMAN)";
  Mesh body = read_obj(path);  // +Y up, facing +Z; the helper geometry (eyes, teeth, joint cubes) comes along
  body.texcoords.resize(0, 2);
  body.triangle_texcoords.resize(0, 3);
  constexpr std::array axes = {Axis::positive_x, Axis::negative_x, Axis::positive_y, Axis::negative_y, Axis::positive_z, Axis::negative_z};
  int conventions = 0;
  for (const Axis up : axes) {
    for (const Axis front : axes) {
      if (std::abs(axis_vector(up).dot(axis_vector(front))) > 0.5f) continue;
      Mesh turned = body;
      turned.vertices = body.vertices * rotation_to_canonical(up, front);  // canonical → file, as row vectors
      const Orientation found = orientation_from_shape(turned);
      if (up == Axis::negative_y) {
        EXPECT_EQ(found.up, Axis::positive_y);  // the shape never turns a +Y file over
      } else {
        EXPECT_EQ(axis_name(found.up) + axis_name(found.front), axis_name(up) + axis_name(front)) << found.evidence;
      }
      ++conventions;
    }
  }
  EXPECT_EQ(conventions, 24);
}

}  // namespace
}  // namespace skinpose
