#include "skinpose/io/ply_io.h"

#include <bit>
#include <cstring>

#include <gtest/gtest.h>

#include "skinpose/util/error.h"
#include "skinpose/util/read_file.h"
#include "support/expect_error.h"
#include "support/mesh_matchers.h"
#include "support/test_meshes.h"

namespace skinpose {
namespace {

class PlyRoundTrip : public ::testing::TestWithParam<PlyFormat> {};

TEST_P(PlyRoundTrip, IsBitExactAndKeepsOrder) {
  test::ScratchDir dir;
  const Mesh mesh = test::with_arbitrary_floats(test::icosphere(2));
  write_ply(dir.path("sphere.ply"), mesh, GetParam());
  EXPECT_TRUE(test::same_geometry(mesh, read_ply(dir.path("sphere.ply"))));
}

INSTANTIATE_TEST_SUITE_P(AllFormats, PlyRoundTrip,
                         ::testing::Values(PlyFormat::ascii, PlyFormat::binary_little_endian, PlyFormat::binary_big_endian));

TEST(PlyIo, BigEndianFileHasBigEndianBytes) {
  test::ScratchDir dir;
  Mesh mesh;
  mesh.vertices.resize(1, 3);
  mesh.vertices << 1.0f, 2.0f, 3.0f;
  write_ply(dir.path("one.ply"), mesh, PlyFormat::binary_big_endian);
  const std::string bytes = read_file_bytes(dir.path("one.ply"));
  const std::string body = bytes.substr(bytes.find("end_header\n") + 11);
  ASSERT_EQ(body.size(), 12u);
  // 1.0f is 0x3f800000: big-endian puts 0x3f first.
  EXPECT_EQ(static_cast<unsigned char>(body[0]), 0x3f);
  EXPECT_EQ(static_cast<unsigned char>(body[1]), 0x80);
}

TEST(PlyIo, SkipsUnknownPropertiesAndElementsAndTriangulatesPolygons) {
  const std::string text =
      "ply\nformat ascii 1.0\ncomment made by hand\n"
      "element vertex 5\nproperty double x\nproperty double y\nproperty double z\nproperty uchar red\n"
      "property list uchar int extra\n"
      "element face 2\nproperty uchar flags\nproperty list uchar uint vertex_index\n"
      "element material 1\nproperty float shininess\nend_header\n"
      "0 0 0 255 2 7 8\n1 0 0 0 0\n1 1 0 0 1 9\n0 1 0 0 0\n0.5 1.5 0.25 0 0\n"
      "1 4 0 1 2 3\n0 3 2 3 4\n0.5\n";
  const Mesh mesh = parse_ply(text, "custom.ply");
  ASSERT_EQ(mesh.vertex_count(), 5);
  ASSERT_EQ(mesh.triangle_count(), 3);
  EXPECT_EQ(mesh.vertices(4, 2), 0.25f);
  EXPECT_EQ(mesh.triangles.row(1), Eigen::RowVector3i(0, 2, 3));
  EXPECT_EQ(mesh.triangles.row(2), Eigen::RowVector3i(2, 3, 4));
}

TEST(PlyIo, AnElementWithoutPropertiesIsSkippedHoweverManyItDeclares) {
  // Fuzzing found a header declaring 10^15 instances of an element with no properties: the
  // reader looped over them, reading nothing (docs/reliability.md).
  const std::string text =
      "ply\nformat ascii 1.0\nelement nothing 1000000000000000\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  const Mesh mesh = parse_ply(text, "empty_element.ply");
  EXPECT_EQ(mesh.vertex_count(), 3);
  EXPECT_EQ(mesh.triangle_count(), 1);
}

TEST(PlyIo, TruncatedBinaryNamesTheElement) {
  test::ScratchDir dir;
  write_ply(dir.path("full.ply"), test::icosphere(1), PlyFormat::binary_little_endian);
  std::string bytes = read_file_bytes(dir.path("full.ply"));
  bytes.resize(bytes.size() - 30);
  const std::string message = test::error_message<ParseError>([&] { parse_ply(bytes, "cut.ply"); });
  EXPECT_EQ(message, "cut.ply: truncated: data ends inside face 77 of 80");
}

TEST(PlyIo, TruncatedAsciiNamesTheMissingVertex) {
  const std::string text = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n1 0 0\n";
  const std::string message = test::error_message<ParseError>([&] { parse_ply(text, "short.ply"); });
  EXPECT_EQ(message, "short.ply: truncated: vertex 2 of 3 is missing");
}

TEST(PlyIo, BadHeadersAreParseErrors) {
  EXPECT_THROW(parse_ply("plx\n", "a.ply"), ParseError);
  EXPECT_THROW(parse_ply("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n", "b.ply"), ParseError);  // no end_header
  EXPECT_THROW(parse_ply("ply\nformat ascii 1.0\nelement vertex 1\nproperty quux x\nend_header\n", "c.ply"), ParseError);
  EXPECT_THROW(parse_ply("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n1\n", "d.ply"), ParseError);  // no y, z
}

TEST(PlyIo, TooManyVerticesIsRejectedBeforeReading) {
  const std::string message = test::error_message<InvalidInputError>([&] { parse_ply("ply\nformat binary_little_endian 1.0\nelement vertex 6000000\nproperty float x\nproperty float y\nproperty float z\nend_header\n", "huge.ply"); });
  EXPECT_EQ(message, "huge.ply: 6000000 vertices is more than the limit of 5000000");
}

TEST(PlyIo, FaceIndexOutOfRangeIsInvalidInput) {
  const std::string text =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n";
  EXPECT_THROW(parse_ply(text, "range.ply"), InvalidInputError);
}

}  // namespace
}  // namespace skinpose
