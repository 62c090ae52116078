#include "skinpose/io/off_io.h"

#include <gtest/gtest.h>

#include "skinpose/util/error.h"
#include "support/expect_error.h"
#include "support/mesh_matchers.h"
#include "support/test_meshes.h"

namespace skinpose {
namespace {

TEST(OffIo, RoundTripIsBitExactAndKeepsOrder) {
  test::ScratchDir dir;
  const Mesh mesh = test::with_arbitrary_floats(test::icosphere(2));
  write_off(dir.path("sphere.off"), mesh);
  EXPECT_TRUE(test::same_geometry(mesh, read_off(dir.path("sphere.off"))));
}

TEST(OffIo, CountsOnHeaderLineCommentsColorsAndPolygons) {
  const Mesh mesh = parse_off(
      "COFF 4 2 0\n# a comment\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n\n1 1 0 0 0 255 255\n0 1 0 9 9 9 9\n"
      "4 0 1 2 3 128 128 128\n3 0 2 3\n",
      "color.off");
  EXPECT_EQ(mesh.vertex_count(), 4);
  ASSERT_EQ(mesh.triangle_count(), 3);
  EXPECT_EQ(mesh.triangles.row(1), Eigen::RowVector3i(0, 2, 3));
}

TEST(OffIo, TruncatedFileSaysWhatIsMissing) {
  const std::string message = test::error_message<ParseError>([&] { parse_off("OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n", "cut.off"); });
  EXPECT_EQ(message, "cut.off: truncated: expected 2 faces, found 1");
  EXPECT_THROW(parse_off("OFF\n3 1 0\n0 0 0\n", "cutv.off"), ParseError);
  EXPECT_THROW(parse_off("OFF\n", "nocounts.off"), ParseError);
}

TEST(OffIo, BadHeaderAndIndicesAreRejected) {
  EXPECT_THROW(parse_off("PLY\n1 0 0\n0 0 0\n", "wrong.off"), ParseError);
  EXPECT_THROW(parse_off("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n", "range.off"), InvalidInputError);
  EXPECT_THROW(parse_off("OFF\n0 0 0\n", "empty.off"), InvalidInputError);
  EXPECT_THROW(parse_off("OFF\n7000000 0 0\n", "huge.off"), InvalidInputError);
}

}  // namespace
}  // namespace skinpose
