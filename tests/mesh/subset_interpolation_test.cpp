#include "skinpose/mesh/subset_interpolation.h"

#include <gtest/gtest.h>

#include "skinpose/util/error.h"
#include "support/test_meshes.h"

namespace skinpose {
namespace {

TEST(SubsetInterpolation, KeepsKnownValuesAndFillsTheRestSmoothly) {
  const Mesh mesh = test::grid(10, 10);  // unit square, spacing 0.1
  std::vector<std::int32_t> known;
  for (int v = 0; v < mesh.vertex_count(); ++v) {
    const auto p = mesh.vertices.row(v);
    const bool border = p.x() == 0 || p.x() == 1 || p.y() == 0 || p.y() == 1;
    if (border || v % 3 == 0) known.push_back(v);  // a fixed border: the fill is a Dirichlet problem
  }
  VertexValues values(known.size(), 1);
  for (std::size_t i = 0; i < known.size(); ++i) values(i, 0) = mesh.vertices(known[i], 0);  // f = x
  const VertexValues filled = SubsetInterpolator(mesh, known).interpolate(values);
  ASSERT_EQ(filled.rows(), mesh.vertex_count());
  for (std::size_t i = 0; i < known.size(); ++i) EXPECT_EQ(filled(known[i], 0), values(i, 0));
  // A linear function is harmonic (the uniform mean reproduces it on this grid's 6-rings), so
  // the fill converges to it from the nearest-vertex start, which is off by up to a spacing.
  const SubsetInterpolator interpolator(mesh, known);
  float nearest_error = 0;
  for (int v = 0; v < mesh.vertex_count(); ++v) {
    EXPECT_NEAR(filled(v, 0), mesh.vertices(v, 0), 0.005f) << v;
    nearest_error = std::max(nearest_error, std::abs(values(interpolator.nearest_known()[v], 0) - mesh.vertices(v, 0)));
  }
  EXPECT_GT(nearest_error, 0.09f);
}

TEST(SubsetInterpolation, ValuesTravelAlongTheSurfaceNotAcrossAGap) {
  // Two strips 1 mm apart, not connected; the only known vertex of strip B is far away.
  Mesh a = test::grid(10, 2), b = test::grid(10, 2);
  b.vertices.col(2).array() += 0.001f;
  Mesh both;
  both.vertices.resize(a.vertex_count() * 2, 3);
  both.vertices << a.vertices, b.vertices;
  both.triangles.resize(a.triangle_count() * 2, 3);
  both.triangles << a.triangles, (b.triangles.array() + a.vertex_count()).matrix();
  const std::vector<std::int32_t> known = {0, a.vertex_count() + 9};  // a corner of A, the far end of B
  VertexValues values(2, 1);
  values << 1.0f, 2.0f;
  const VertexValues filled = SubsetInterpolator(both, known).interpolate(values);
  for (int v = 0; v < a.vertex_count(); ++v) EXPECT_EQ(filled(v, 0), 1.0f);
  for (int v = a.vertex_count(); v < both.vertex_count(); ++v) EXPECT_EQ(filled(v, 0), 2.0f);
}

TEST(SubsetInterpolation, RejectsBadInput) {
  const Mesh mesh = test::grid(3, 3);
  EXPECT_THROW(SubsetInterpolator(mesh, {}), InvalidInputError);
  EXPECT_THROW(SubsetInterpolator(mesh, {100}), InvalidInputError);
  const SubsetInterpolator interpolator(mesh, {0, 4});
  EXPECT_THROW(interpolator.interpolate(VertexValues::Zero(3, 1)), InvalidInputError);
}

}  // namespace
}  // namespace skinpose
