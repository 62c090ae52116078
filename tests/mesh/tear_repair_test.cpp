#include "skinpose/mesh/tear_repair.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "skinpose/mesh/topology.h"
#include "support/test_meshes.h"

namespace skinpose {
namespace {

/// The largest factor by which an edge's posed length differs from its rest length.
double worst_stretch(const Mesh& rest, const Vertices& posed) {
  const Edges edges = unique_edges(rest.triangles);
  double worst = 1;
  for (Eigen::Index e = 0; e < edges.rows(); ++e) {
    const double a = (rest.vertices.row(edges(e, 0)) - rest.vertices.row(edges(e, 1))).norm();
    const double b = (posed.row(edges(e, 0)) - posed.row(edges(e, 1))).norm();
    worst = std::max({worst, a / b, b / a});
  }
  return worst;
}

/// `mesh` turned 70° about an oblique axis and moved, as a pose would carry it.
Vertices turned(const Vertices& vertices) {
  const Eigen::Matrix3f turn = Eigen::AngleAxisf(1.2f, Eigen::Vector3f(1, 2, 0.5f).normalized()).toRotationMatrix();
  return ((vertices * turn.transpose()).rowwise() + Eigen::RowVector3f(0.3f, -1.0f, 2.0f)).eval();
}

TEST(TearRepair, APulledVertexTakesItsRestShapeTurnedAsItsSurroundings) {
  const Mesh rest = test::icosphere(3);  // 642 vertices, edges about 0.1
  const Vertices truth = turned(rest.vertices);
  Vertices posed = truth;
  posed.row(100) += Eigen::RowVector3f(0.4f, 0.1f, 0.0f);  // a skinning tear: 4× its edges
  ASSERT_GT(worst_stretch(rest, posed), 3.0);

  const TearRepair repair = repair_tears(rest, posed);
  EXPECT_EQ(repair.torn_edges, 5);           // five of its six edges past 2×
  EXPECT_EQ(repair.stretched_edges, 6);      // and the sixth past 1.8×
  EXPECT_GT(repair.patch_vertices, 7);       // with a ring around them
  EXPECT_LT(repair.patch_vertices, 60);
  EXPECT_LT(worst_stretch(rest, posed), 1.05);
  EXPECT_LT((posed.row(100) - truth.row(100)).norm(), 1e-4f);
  // Away from the patch nothing moves.
  Eigen::Index moved = 0;
  for (Eigen::Index v = 0; v < posed.rows(); ++v) moved += (posed.row(v) - truth.row(v)).norm() > 1e-6f ? 1 : 0;
  EXPECT_LE(moved, repair.patch_vertices);
}

TEST(TearRepair, AnUntornSurfaceIsLeftExactlyAsItIs) {
  const Mesh rest = test::icosphere(2);
  Vertices posed = turned(rest.vertices);
  posed.col(1) *= 1.4f;  // stretched, but under the onset of 1.8×
  const Vertices before = posed;
  const TearRepair repair = repair_tears(rest, posed);
  EXPECT_EQ(repair.torn_edges, 0);
  EXPECT_EQ(repair.patch_vertices, 0);
  EXPECT_TRUE(posed == before);
}

TEST(TearRepair, TheMendFadesInBetweenTheOnsetAndATear) {
  const Mesh rest = test::icosphere(3);
  const Vertices truth = turned(rest.vertices);
  // Vertex 100 pulled out along its normal until its worst edge is 1.9× as long: half-way
  // from the onset (1.8×) to a tear (2×), so it comes about half-way back.
  const Eigen::RowVector3f normal = (truth.row(100) - Eigen::RowVector3f(0.3f, -1.0f, 2.0f)).normalized();  // the sphere's centre, moved
  const auto pulled = [&](float by) {
    Vertices out = truth;
    out.row(100) += by * normal;
    return out;
  };
  float low = 0, high = 1;
  for (int step = 0; step < 40; ++step) (worst_stretch(rest, pulled(0.5f * (low + high))) < 1.9 ? low : high) = 0.5f * (low + high);
  const float pull = low;
  Vertices posed = pulled(pull);
  const TearRepair repair = repair_tears(rest, posed);
  ASSERT_EQ(repair.torn_edges, 0);
  ASSERT_GE(repair.stretched_edges, 1);
  const float after = (posed.row(100) - truth.row(100)).norm();
  EXPECT_GT(after, 0.35f * pull);
  EXPECT_LT(after, 0.65f * pull);
}

TEST(TearRepair, APartTornAllOverWithNothingToHoldItTurnsRigidly) {
  const Mesh rest = test::two_tetrahedra();
  Vertices posed = rest.vertices;
  const Eigen::Matrix3f turn = Eigen::AngleAxisf(0.7f, Eigen::Vector3f::UnitZ()).toRotationMatrix();
  posed.topRows(4) = (rest.vertices.topRows(4) * turn.transpose()).eval();
  posed.row(0) += Eigen::RowVector3f(-2, -2, -2);  // the first tetrahedron turned, one corner flung out: three edges torn
  const TearRepair repair = repair_tears(rest, posed);
  EXPECT_EQ(repair.torn_edges, 3);
  EXPECT_EQ(repair.patch_vertices, 0);
  EXPECT_EQ(repair.rigid_parts, 1);
  EXPECT_LT(worst_stretch(rest, posed), 1.01);  // its rest shape again, under one motion
  EXPECT_TRUE(posed.bottomRows(4) == rest.vertices.bottomRows(4));  // the other, untorn, untouched
}

TEST(TearRepair, SliversThatChangeByAHairAreNotTears) {
  Mesh rest = test::grid(4, 4);  // edges 0.25
  rest.vertices(6, 0) += 0.2499f;  // vertex 6 nearly on vertex 7: an edge of 0.0001
  Vertices posed = rest.vertices;
  posed(6, 0) -= 0.0005f;  // that edge 6× longer, by half a millimetre
  EXPECT_EQ(repair_tears(rest, posed).torn_edges, 0);
}

}  // namespace
}  // namespace skinpose
