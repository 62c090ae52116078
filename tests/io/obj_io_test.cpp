#include "skinpose/io/obj_io.h"

#include <gtest/gtest.h>

#include "skinpose/util/error.h"
#include "support/expect_error.h"
#include "support/mesh_matchers.h"
#include "support/test_meshes.h"

namespace skinpose {
namespace {

TEST(ObjIo, RoundTripIsBitExactAndKeepsOrder) {
  test::ScratchDir dir;
  const Mesh mesh = test::with_arbitrary_floats(test::icosphere(2));
  write_obj(dir.path("sphere.obj"), mesh);
  EXPECT_TRUE(test::same_geometry(mesh, read_obj(dir.path("sphere.obj"))));
}

TEST(ObjIo, ObjectsRoundTripAndObjectsSharingVerticesAreReadAsOne) {
  test::ScratchDir dir;
  const Mesh mesh = test::merged_objects({{"body", test::icosphere(1)}, {"left eye", test::two_tetrahedra()}});
  write_obj(dir.path("scene.obj"), mesh);
  const Mesh back = read_obj(dir.path("scene.obj"));
  EXPECT_TRUE(test::same_geometry(mesh, back));
  ASSERT_EQ(back.objects.size(), 2u);
  EXPECT_EQ(back.objects[1].name, "left eye");
  EXPECT_EQ(back.objects[1].first_vertex, mesh.objects[1].first_vertex);
  EXPECT_EQ(back.objects[1].triangle_count, mesh.objects[1].triangle_count);
  // Legal OBJ, but not objects of their own: the second face uses the first object's vertex 1.
  const Mesh shared = parse_obj("o a\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\no b\nv 0 0 1\nv 1 0 1\nf 4 5 1\n", "shared.obj");
  EXPECT_TRUE(shared.objects.empty());
  EXPECT_EQ(shared.triangle_count(), 2);
  // Faces before the first `o` make an object of their own.
  const Mesh leading = parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\no  cap \nv 0 0 1\nv 1 0 1\nv 0 1 1\nf 4 5 6\n", "leading.obj");
  ASSERT_EQ(leading.objects.size(), 2u);
  EXPECT_EQ(leading.objects[1].name, "cap");
  EXPECT_EQ(leading.objects[1].first_vertex, 3);
}

TEST(ObjIo, PolygonsAreFanTriangulated) {
  const Mesh mesh = parse_obj(
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 1.5 0\nv 2 0 0\n"
      "f 1 2 3 4\n"       // quad: 2 triangles
      "f 1 2 6 3 5\n"     // pentagon: 3 triangles
      "f 2 6 3\n",        // triangle
      "poly.obj");
  ASSERT_EQ(mesh.triangle_count(), 6);
  EXPECT_EQ(mesh.triangles.row(0), Eigen::RowVector3i(0, 1, 2));
  EXPECT_EQ(mesh.triangles.row(1), Eigen::RowVector3i(0, 2, 3));
  EXPECT_EQ(mesh.triangles.row(4), Eigen::RowVector3i(0, 2, 4));
}

TEST(ObjIo, NegativeIndicesAndCornerFormsResolve) {
  const Mesh mesh = parse_obj(
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\n"
      "f -3/-3/-1 -2/-2/-1 -1/-1/-1\n"
      "f 1//1 2//1 3//1\n"
      "f 1/1 2/2 3/3\n",
      "neg.obj");
  ASSERT_EQ(mesh.triangle_count(), 3);
  for (int f = 0; f < 3; ++f) EXPECT_EQ(mesh.triangles.row(f), Eigen::RowVector3i(0, 1, 2));
  ASSERT_EQ(mesh.triangle_texcoords.rows(), 3);
  EXPECT_EQ(mesh.triangle_texcoords.row(0), Eigen::RowVector3i(0, 1, 2));
  EXPECT_EQ(mesh.triangle_texcoords.row(1), Eigen::RowVector3i(-1, -1, -1));
}

TEST(ObjIo, TexcoordsRoundTrip) {
  test::ScratchDir dir;
  const Mesh mesh = parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0.25 0.5\nvt 0.75 0.125\nvt 0.1 0.9\nf 1/1 2/2 3/3\nf 2 4 3\n", "uv.obj");
  write_obj(dir.path("uv.obj"), mesh);
  const Mesh back = read_obj(dir.path("uv.obj"));
  EXPECT_TRUE(test::same_geometry(mesh, back));
  EXPECT_EQ(back.texcoords, mesh.texcoords);
  EXPECT_EQ(back.triangle_texcoords, mesh.triangle_texcoords);
}

TEST(ObjIo, ExtraVertexColumnsAndStatementsAreIgnored) {
  const Mesh mesh = parse_obj("# comment\nmtllib a.mtl\no body\ng skin\nv 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 0 0 1\nusemtl m\ns 1\nf 1 2 3\nl 1 2\n", "x.obj");
  EXPECT_EQ(mesh.vertex_count(), 3);
  EXPECT_EQ(mesh.triangle_count(), 1);
  EXPECT_EQ(mesh.vertices(2, 1), 1.0f);
}

TEST(ObjIo, CrlfLineEndingsParse) {
  const Mesh mesh = parse_obj("v 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nf 1 2 3\r\n", "crlf.obj");
  EXPECT_EQ(mesh.triangle_count(), 1);
  EXPECT_EQ(mesh.vertices(1, 0), 1.0f);
}

TEST(ObjIo, TruncatedVertexLineNamesFileAndLine) {
  const std::string message = test::error_message<ParseError>([&] { parse_obj("v 0 0 0\nv 1 0 0\nv 0 1", "cut.obj"); });
  EXPECT_EQ(message, "cut.obj:3: vertex has fewer than 3 coordinates (truncated file?)");
}

TEST(ObjIo, FaceIndexOutOfRangeIsRejected) {
  const std::string message = test::error_message<ParseError>([&] { parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", "range.obj"); });
  EXPECT_EQ(message, "range.obj:4: vertex index 9 out of range (3 defined so far)");
  EXPECT_THROW(parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", "zero.obj"), ParseError);
  EXPECT_THROW(parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -4 1 2\n", "neg.obj"), ParseError);
}

TEST(ObjIo, MalformedNumbersAndShortFacesAreRejected) {
  EXPECT_THROW(parse_obj("v 0 zero 0\n", "bad.obj"), ParseError);
  EXPECT_THROW(parse_obj("v 0 0 0\nv 1 0 0\nf 1 2\n", "short.obj"), ParseError);
}

TEST(ObjIo, NanAndEmptyAreInvalidInput) {
  const std::string message = test::error_message<InvalidInputError>([&] { parse_obj("v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n", "nan.obj"); });
  EXPECT_NE(message.find("nan.obj: vertex 1 has a non-finite coordinate"), std::string::npos);
  EXPECT_THROW(parse_obj("v inf 0 0\n", "inf.obj"), InvalidInputError);
  EXPECT_THROW(parse_obj("# nothing here\n", "empty.obj"), InvalidInputError);
}

}  // namespace
}  // namespace skinpose
