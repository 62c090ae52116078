#include "skinpose/mesh/isosurface.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "skinpose/mesh/topology.h"
#include "skinpose/util/error.h"

namespace skinpose {
namespace {

/// Signed volume from the winding: positive when every triangle faces outward.
double signed_volume(const Mesh& mesh) {
  double volume = 0.0;
  for (Eigen::Index f = 0; f < mesh.triangles.rows(); ++f) {
    const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(f, 0)).transpose().cast<double>();
    const Eigen::Vector3d b = mesh.vertices.row(mesh.triangles(f, 1)).transpose().cast<double>();
    const Eigen::Vector3d c = mesh.vertices.row(mesh.triangles(f, 2)).transpose().cast<double>();
    volume += a.dot(b.cross(c)) / 6.0;
  }
  return volume;
}

void expect_closed_manifold(const Mesh& mesh) {
  const EdgeIncidence incidence = edge_incidence(mesh.triangles);
  EXPECT_EQ(incidence.boundary_edges, 0);
  EXPECT_EQ(incidence.non_manifold_edges, 0);
}

TEST(Isosurface, ASphereIsAClosedOutwardFacingSphere) {
  const Mesh sphere = isosurface([](const Eigen::Vector3f& p) { return p.norm() - 1.0f; }, Eigen::Vector3f::Constant(-1.3f),
                                 Eigen::Vector3f::Constant(1.3f), 0.1f);
  ASSERT_GT(sphere.vertex_count(), 500);
  expect_closed_manifold(sphere);
  EXPECT_EQ(euler_characteristic(sphere.triangles), 2);
  for (int v = 0; v < sphere.vertex_count(); ++v) EXPECT_NEAR(sphere.vertices.row(v).norm(), 1.0f, 0.02f);
  EXPECT_NEAR(signed_volume(sphere), 4.0 / 3.0 * EIGEN_PI, 0.1);
}

TEST(Isosurface, TwoBlobsAndATorusKeepTheirTopology) {
  // Two spheres far apart and a torus: three closed pieces, the torus of genus one.
  const auto field = [](const Eigen::Vector3f& p) {
    const float a = (p - Eigen::Vector3f(-2, 0, 0)).norm() - 0.5f, b = (p - Eigen::Vector3f(2, 0, 0)).norm() - 0.5f;
    const float ring = Eigen::Vector2f(Eigen::Vector2f(p.x(), p.z()).norm() - 0.8f, p.y()).norm() - 0.25f;
    return std::min({a, b, ring});
  };
  const Mesh mesh = isosurface(field, Eigen::Vector3f(-3, -1, -1.5f), Eigen::Vector3f(3, 1, 1.5f), 0.05f);
  expect_closed_manifold(mesh);
  EXPECT_EQ(connected_components(mesh.vertex_count(), mesh.triangles).count, 3);
  EXPECT_EQ(euler_characteristic(mesh.triangles), 2 + 2 + 0);
  EXPECT_GT(signed_volume(mesh), 0.0);
}

TEST(Isosurface, AGridTooFineOrABadSpacingIsRefused) {
  const auto field = [](const Eigen::Vector3f& p) { return p.norm() - 1.0f; };
  EXPECT_THROW(isosurface(field, Eigen::Vector3f::Zero(), Eigen::Vector3f::Ones(), 0.0f), InvalidInputError);
  EXPECT_THROW(isosurface(field, Eigen::Vector3f::Zero(), Eigen::Vector3f::Ones(), 1e-4f), InvalidInputError);
  EXPECT_EQ(isosurface(field, Eigen::Vector3f::Constant(3), Eigen::Vector3f::Constant(4), 0.25f).vertex_count(), 0);  // all outside
}

}  // namespace
}  // namespace skinpose
