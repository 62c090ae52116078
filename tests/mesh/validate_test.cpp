#include "skinpose/mesh/validate.h"

#include <limits>

#include <gtest/gtest.h>

#include "skinpose/util/error.h"
#include "support/expect_error.h"
#include "support/test_meshes.h"

namespace skinpose {
namespace {

std::string message_of(const Mesh& mesh) {
  return test::error_message<InvalidInputError>([&] { validate_mesh(mesh, "m.obj"); });
}

TEST(ValidateMesh, AcceptsGoodMeshesAndPointClouds) {
  EXPECT_NO_THROW(validate_mesh(test::icosphere(1), "ok.obj"));
  Mesh points;
  points.vertices = test::cube().vertices;
  EXPECT_NO_THROW(validate_mesh(points, "points.ply"));
}

TEST(ValidateMesh, NamesEachProblem) {
  EXPECT_EQ(message_of(Mesh{}), "m.obj: mesh has no vertices");
  Mesh nan = test::cube();
  nan.vertices(2, 2) = std::numeric_limits<float>::infinity();
  EXPECT_EQ(message_of(nan), "m.obj: vertex 2 has a non-finite coordinate (0, 1, inf)");
  Mesh range = test::cube();
  range.triangles(4, 1) = 8;
  EXPECT_EQ(message_of(range), "m.obj: triangle 4 references vertex 8, but the mesh has 8 vertices");
  EXPECT_THROW(check_vertex_count(kMaxVertexCount + 1, "big.ply"), InvalidInputError);
  EXPECT_NO_THROW(check_vertex_count(kMaxVertexCount, "big.ply"));
}

TEST(ValidateMesh, ChecksSkinShapes) {
  Mesh mesh = test::cube();
  mesh.skin = test::chain_skin(8, 2);
  EXPECT_NO_THROW(validate_mesh(mesh, "m.glb"));
  mesh.skin->vertex_joints(3, 0) = 5;
  EXPECT_EQ(message_of(mesh), "m.obj: vertex 3 is weighted to joint 5, but the skin has 2 joints");
  mesh.skin->vertex_joints(3, 0) = 0;
  mesh.skin->joint_parents[1] = 1;
  EXPECT_EQ(message_of(mesh), "m.obj: joint 'joint_1' has invalid parent index 1");
}

TEST(ValidateMesh, ObjectsMustTileTheMeshEachOnItsOwnVertices) {
  Mesh mesh = test::two_tetrahedra();  // vertices 0–3 and 4–7, triangles 0–3 and 4–7
  mesh.objects = {{"a", 0, 4, 0, 4}, {"b", 4, 4, 4, 4}};
  EXPECT_NO_THROW(validate_mesh(mesh, "m.glb"));
  mesh.objects[1].first_vertex = 5;
  EXPECT_EQ(message_of(mesh), "m.obj: object 'b' does not follow the one before it");
  mesh.objects[1] = {"b", 4, 5, 4, 4};
  EXPECT_EQ(message_of(mesh), "m.obj: object 'b' reaches past the mesh's 8 vertices and 8 triangles");
  mesh.objects = {{"a", 0, 4, 0, 5}, {"b", 4, 4, 5, 3}};
  EXPECT_EQ(message_of(mesh), "m.obj: object 'a' has a triangle on another object's vertices");
  mesh.objects = {{"a", 0, 4, 0, 4}};
  EXPECT_EQ(message_of(mesh), "m.obj: the objects hold 4 of 8 vertices and 4 of 8 triangles");
}

}  // namespace
}  // namespace skinpose
