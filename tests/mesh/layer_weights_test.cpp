#include "skinpose/mesh/layer_weights.h"

#include <cmath>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "skinpose/mesh/point_grid.h"
#include "skinpose/util/error.h"
#include "support/test_meshes.h"

namespace skinpose {
namespace {

/// The part of `mesh` above y = 0.2 (a cap), its vertices renumbered.
Mesh cap(const Mesh& mesh) {
  std::vector<std::int32_t> index(static_cast<std::size_t>(mesh.vertex_count()), -1);
  Mesh out;
  std::vector<Eigen::RowVector3i> faces;
  std::vector<Eigen::RowVector3f> points;
  for (Eigen::Index f = 0; f < mesh.triangles.rows(); ++f) {
    bool above = true;
    for (int c = 0; c < 3; ++c) above = above && mesh.vertices(mesh.triangles(f, c), 1) > 0.2f;
    if (!above) continue;
    Eigen::RowVector3i face;
    for (int c = 0; c < 3; ++c) {
      std::int32_t& i = index[static_cast<std::size_t>(mesh.triangles(f, c))];
      if (i < 0) i = static_cast<std::int32_t>(points.size()), points.push_back(mesh.vertices.row(mesh.triangles(f, c)));
      face[c] = i;
    }
    faces.push_back(face);
  }
  out.vertices.resize(static_cast<Eigen::Index>(points.size()), 3);
  for (std::size_t i = 0; i < points.size(); ++i) out.vertices.row(static_cast<Eigen::Index>(i)) = points[i];
  out.triangles.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (std::size_t f = 0; f < faces.size(); ++f) out.triangles.row(static_cast<Eigen::Index>(f)) = faces[f];
  return out;
}

TEST(PointGrid, FindsTheNearestPointAsBruteForceDoes) {
  const Mesh sphere = test::icosphere(3);
  const PointGrid grid(sphere.vertices);
  for (const Eigen::RowVector3f& p : {Eigen::RowVector3f(0.1f, 0.2f, 0.3f), Eigen::RowVector3f(3, -2, 1), Eigen::RowVector3f(0, 0, 1.01f)}) {
    Eigen::Index brute = 0;
    const float squared = (sphere.vertices.rowwise() - p).rowwise().squaredNorm().minCoeff(&brute);
    const PointGrid::Nearest found = grid.nearest(p);
    EXPECT_EQ(found.index, brute);
    EXPECT_FLOAT_EQ(found.squared, squared);
    const float distance = std::sqrt(squared);
    EXPECT_EQ(grid.nearest(p, distance * 1.01f).index, brute);  // within reach: the same point
    EXPECT_EQ(grid.nearest(p, distance * 0.99f).index, -1);     // beyond it: none
  }
}

TEST(LayerWeights, AShellOnTheBodyTakesItsWeightsAndAPartReachingAwayKeepsItsOwn) {
  const Mesh sphere = test::icosphere(2), hat = cap(test::icosphere(2)), small = test::icosphere(1);
  // A body, a cap just outside it (a hat), and a limb that touches it and reaches away.
  const Mesh mesh = test::joined({{sphere, 1.0f, {0, 0, 0}}, {hat, 1.03f, {0, 0, 0}}, {small, 0.3f, {1.28f, 0, 0}}});
  const Eigen::Index body = sphere.vertices.rows(), shell = hat.vertices.rows(), limb = small.vertices.rows();
  JointIndices joints(mesh.vertex_count(), 2);
  JointWeights weights(mesh.vertex_count(), 2);
  for (Eigen::Index v = 0; v < mesh.vertex_count(); ++v) {
    joints.row(v) << static_cast<std::int32_t>(v % 24), static_cast<std::int32_t>((v + 7) % 24);  // every vertex its own
    weights.row(v) << 0.75f, 0.25f;
  }
  const JointIndices own_joints = joints;
  const LayeredParts layered = give_layers_the_weights_beneath(mesh, 0.05f, joints, weights);
  EXPECT_EQ(layered.parts, 1);
  EXPECT_EQ(layered.vertices, shell);
  for (Eigen::Index v = body; v < body + shell; ++v) {
    Eigen::Index under = 0;
    (mesh.vertices.topRows(body).rowwise() - mesh.vertices.row(v)).rowwise().squaredNorm().minCoeff(&under);
    EXPECT_EQ(joints.row(v), own_joints.row(under)) << v;
  }
  EXPECT_EQ(joints.topRows(body), own_joints.topRows(body));          // the body keeps its own
  EXPECT_EQ(joints.bottomRows(limb), own_joints.bottomRows(limb));    // and so does the limb
  // Nothing is close enough at a tiny distance: nothing changes.
  JointIndices untouched = own_joints;
  EXPECT_EQ(give_layers_the_weights_beneath(mesh, 1e-4f, untouched, weights).parts, 0);
  EXPECT_EQ(untouched, own_joints);
  JointIndices wrong(3, 2);
  EXPECT_THROW(give_layers_the_weights_beneath(mesh, 0.05f, wrong, weights), InvalidInputError);
}

// Minetest's figures: boxes of 8 corners. An arm hanging flush against the trunk has half its
// corners on it but one side of six; a shell around the trunk's top half lies on it with all
// but its bottom, which is inside.
TEST(LayerWeights, ABoxFiguresArmAgainstItsTrunkIsNoLayerAndAShellOverItIs) {
  const Mesh box = test::cube();
  Mesh shell = box;
  shell.vertices = (shell.vertices.array().rowwise() * Eigen::Array3f(1.02f, 0.5f, 1.02f).transpose()).matrix();
  const Mesh figure = test::joined({{box, 1.0f, {0, 0, 0}}, {box, 0.4f, {1.0f, 0.3f, 0.3f}}, {shell, 1.0f, {-0.01f, 0.51f, -0.01f}}});
  JointIndices joints(figure.vertex_count(), 1);
  JointWeights weights = JointWeights::Ones(figure.vertex_count(), 1);
  for (Eigen::Index v = 0; v < figure.vertex_count(); ++v) joints(v, 0) = static_cast<std::int32_t>(v);
  const JointIndices own = joints;
  const LayeredParts layered = give_layers_the_weights_beneath(figure, 0.03f, joints, weights);
  EXPECT_EQ(layered.parts, 1);
  EXPECT_EQ(layered.vertices, 8);
  EXPECT_EQ(joints.middleRows(8, 8), own.middleRows(8, 8));  // the arm keeps its own
  for (const int top : {2, 3, 6, 7}) EXPECT_EQ(joints(16 + top, 0), own(top, 0)) << top;  // the shell's top corners: the trunk's beneath
}

}  // namespace
}  // namespace skinpose
