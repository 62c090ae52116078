#include "skinpose/mesh/subdivide.h"

#include <gtest/gtest.h>

#include "skinpose/mesh/geometry.h"
#include "support/test_meshes.h"

namespace skinpose {
namespace {

TEST(Subdivide, SplitsEveryEdgeAndEveryTriangle) {
  const Mesh sphere = test::icosphere(1);  // V 42, E 120, F 80
  const Subdivision s = subdivide_midpoints(sphere);
  EXPECT_EQ(s.mesh.vertex_count(), 42 + 120);
  EXPECT_EQ(s.mesh.triangle_count(), 4 * 80);
  EXPECT_EQ(s.mesh.vertices.topRows(42), sphere.vertices);
  for (Eigen::Index e = 0; e < s.edges.rows(); ++e) {
    EXPECT_TRUE(s.mesh.vertices.row(42 + e).isApprox(0.5f * (sphere.vertices.row(s.edges(e, 0)) + sphere.vertices.row(s.edges(e, 1)))));
  }
  // Flat 4-to-1 splits keep the area; the result is a closed mesh again (Euler χ = 2).
  EXPECT_NEAR(surface_area(s.mesh), surface_area(sphere), 1e-4);
  EXPECT_EQ(s.mesh.vertex_count() - unique_edges(s.mesh.triangles).rows() + s.mesh.triangle_count(), 2);
}

TEST(Subdivide, NewVerticesBlendTheirEdgesWeights) {
  const Mesh quad = test::grid(1, 1);  // 4 vertices, one joint each
  Rig rig;
  rig.joint_names = {"a", "b", "c", "d"};
  rig.joint_parents = {-1, 0, 0, 0};
  rig.joints = JointPositions::Zero(4, 3);
  rig.vertex_joints = (JointIndices(4, 1) << 0, 1, 2, 3).finished();
  rig.vertex_weights = JointWeights::Ones(4, 1);
  const Subdivision s = subdivide_midpoints(quad);
  const Rig fine = subdivided_rig(rig, s);
  ASSERT_EQ(fine.vertex_count(), s.mesh.vertex_count());
  EXPECT_NO_THROW(validate_rig(fine, "subdivided"));
  // One slot per vertex: a midpoint keeps one of its two equal halves, renormalised to 1.
  for (Eigen::Index e = 0; e < s.edges.rows(); ++e) {
    const int joint = fine.vertex_joints(4 + e, 0);
    EXPECT_TRUE(joint == s.edges(e, 0) || joint == s.edges(e, 1));
    EXPECT_FLOAT_EQ(fine.vertex_weights(4 + e, 0), 1.0f);
  }
  Rig two = rig;  // with two slots, both halves survive
  two.vertex_joints = (JointIndices(4, 2) << 0, 0, 1, 0, 2, 0, 3, 0).finished();
  two.vertex_weights = (JointWeights(4, 2) << 1, 0, 1, 0, 1, 0, 1, 0).finished();
  const Rig both = subdivided_rig(two, s);
  EXPECT_FLOAT_EQ(both.vertex_weights(4, 0), 0.5f);
  EXPECT_FLOAT_EQ(both.vertex_weights(4, 1), 0.5f);
}

}  // namespace
}  // namespace skinpose
