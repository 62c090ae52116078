#include "skinpose/body/box_figure.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "skinpose/rig/skeleton.h"
#include "skinpose/body/smpl_body.h"
#include "skinpose/util/error.h"
#include "skinpose/mesh/topology.h"
#include "support/expect_error.h"
#include "support/synthetic_smpl.h"
#include "support/test_meshes.h"

namespace skinpose {
namespace {

class BoxFigureTest : public ::testing::Test {
 protected:
  test::ScratchDir dir;
  std::shared_ptr<const BodyModel> base = std::make_shared<SmplBody>(test::write_synthetic_smpl(dir.path("smpl.npz")));
  std::vector<float> shape = std::vector<float>(test::kSyntheticSmplBetas, 0.0f);

  static Pose turned(int joint, float degrees) {
    Pose pose = Pose::rest(human_skeleton());
    pose.rotations[static_cast<std::size_t>(joint)] = Eigen::AngleAxisf(degrees * static_cast<float>(EIGEN_PI) / 180.0f, Eigen::Vector3f::UnitZ()).toRotationMatrix();
    return pose;
  }
  /// The vertices of box `part` (boxes follow one another in the figure's vertices).
  static Vertices box(const BoxFigureBody& figure, const Vertices& vertices, int part) {
    const int size = 6 * figure.box_subdivisions() * figure.box_subdivisions() + 2;
    return vertices.middleRows(static_cast<Eigen::Index>(part) * size, size);
  }
  /// The triangles of box `part`, indexed into box(figure, ·, part).
  static Triangles box_triangles(const BoxFigureBody& figure, int part) {
    const int size = 6 * figure.box_subdivisions() * figure.box_subdivisions() + 2;
    const Eigen::Index count = figure.triangles().rows() / (figure.vertex_count() / size);
    return figure.triangles().middleRows(count * part, count).array() - size * part;
  }
  /// Whether `point` lies inside the convex closed mesh (all its triangles facing out).
  static bool inside(const Eigen::Vector3f& point, const Vertices& vertices, const Triangles& triangles) {
    for (Eigen::Index t = 0; t < triangles.rows(); ++t) {
      const Eigen::Vector3f a = vertices.row(triangles(t, 0)).transpose(), b = vertices.row(triangles(t, 1)).transpose(),
                            c = vertices.row(triangles(t, 2)).transpose();
      const Eigen::Vector3f normal = (b - a).cross(c - a);
      if (normal.norm() > 0.0f && normal.normalized().dot(point - a) > 1e-5f) return false;
    }
    return true;
  }
  static double signed_volume(const Vertices& vertices, const Triangles& triangles) {
    double volume = 0.0;
    for (Eigen::Index t = 0; t < triangles.rows(); ++t) {
      const Eigen::Vector3d a = vertices.row(triangles(t, 0)).cast<double>(), b = vertices.row(triangles(t, 1)).cast<double>(),
                            c = vertices.row(triangles(t, 2)).cast<double>();
      volume += a.dot(b.cross(c)) / 6.0;
    }
    return volume;
  }
};

TEST_F(BoxFigureTest, EachPartIsOneClosedBoxFacingOutAndRigidToItsFirstJoint) {
  for (const BoxLayout layout : {BoxLayout::coarse, BoxLayout::fine}) {
    const BoxFigureBody figure(base, layout);
    const auto parts = static_cast<int>(box_layout_parts(layout).size());
    EXPECT_EQ(parts, layout == BoxLayout::coarse ? 6 : 15);
    const int n = figure.box_subdivisions();
    ASSERT_EQ(figure.vertex_count(), parts * (6 * n * n + 2));
    const Components components = connected_components(figure.vertex_count(), figure.triangles());
    EXPECT_EQ(components.count, parts);
    const EdgeIncidence incidence = edge_incidence(figure.triangles());
    EXPECT_EQ(incidence.boundary_edges, 0);
    EXPECT_EQ(incidence.non_manifold_edges, 0);
    EXPECT_EQ(euler_characteristic(figure.triangles()), 2 * parts);
    const ShapedBody body = figure.shaped(shape);
    // Each box on its own faces out (a positive volume); summed, one inverted box could hide.
    for (int p = 0; p < parts; ++p) EXPECT_GT(signed_volume(box(figure, body.vertices, p), box_triangles(figure, p)), 0.0) << "box " << p;
    for (int v = 0; v < figure.vertex_count(); ++v) {
      const int part = v / (6 * n * n + 2);
      EXPECT_EQ(figure.vertex_joints()(v, 0), box_layout_parts(layout)[static_cast<std::size_t>(part)][0]);
      EXPECT_FLOAT_EQ(figure.vertex_weights()(v, 0), 1.0f);
      EXPECT_FLOAT_EQ(figure.vertex_weights().row(v).sum(), 1.0f);
    }
  }
}

TEST_F(BoxFigureTest, EveryBaseVertexOfAPartLiesInsideItsBox) {
  const ShapedBody base_body = base->shaped(shape);
  for (const BoxLayout layout : {BoxLayout::coarse, BoxLayout::fine}) {
    const BoxFigureBody figure(base, layout);
    const ShapedBody body = figure.shaped(shape);
    const auto& parts = box_layout_parts(layout);
    for (int v = 0; v < base->vertex_count(); ++v) {
      Eigen::Index heaviest = 0;
      base->vertex_weights().row(v).maxCoeff(&heaviest);
      const int joint = base->vertex_joints()(v, heaviest);
      for (std::size_t p = 0; p < parts.size(); ++p) {
        if (std::find(parts[p].begin(), parts[p].end(), joint) == parts[p].end()) continue;
        EXPECT_TRUE(inside(base_body.vertices.row(v).transpose(), box(figure, body.vertices, static_cast<int>(p)), box_triangles(figure, static_cast<int>(p))))
            << box_layout_name(layout) << ": base vertex " << v << " outside box " << p;
      }
    }
    EXPECT_TRUE(body.joints.isApprox(base_body.joints));
  }
}

TEST_F(BoxFigureTest, PartsMoveRigidlyAndOnlyAtTheJointThatStartsThem) {
  const BoxFigureBody coarse(base, BoxLayout::coarse);
  const ShapedBody body = coarse.shaped(shape);
  const PosedBody rest = coarse.posed(body, Pose::rest(human_skeleton()));
  EXPECT_TRUE(rest.vertices.isApprox(body.vertices, 1e-6f));
  // The elbow is inside the coarse arm: turning it changes nothing.
  const PosedBody elbow = coarse.posed(body, turned(human_skeleton().index("left_elbow"), 60.0f));
  EXPECT_TRUE(elbow.vertices.isApprox(body.vertices, 1e-6f));
  // The shoulder starts the arm: the arm box turns whole (its shape kept), the others stay.
  const PosedBody shoulder = coarse.posed(body, turned(human_skeleton().index("left_shoulder"), 60.0f));
  const Vertices arm_before = box(coarse, body.vertices, 2), arm_after = box(coarse, shoulder.vertices, 2);
  EXPECT_GT((arm_after - arm_before).rowwise().norm().maxCoeff(), 0.01f);
  for (Eigen::Index i = 1; i < arm_before.rows(); ++i) {
    EXPECT_NEAR((arm_before.row(i) - arm_before.row(0)).norm(), (arm_after.row(i) - arm_after.row(0)).norm(), 1e-5f);
  }
  for (const int other : {0, 1, 3, 4, 5}) EXPECT_TRUE(box(coarse, shoulder.vertices, other).isApprox(box(coarse, body.vertices, other), 1e-6f));

  // In the fine layout the elbow starts the forearm: it moves the forearm and the hand only.
  const BoxFigureBody fine(base, BoxLayout::fine);
  const ShapedBody fine_body = fine.shaped(shape);
  const PosedBody fine_elbow = fine.posed(fine_body, turned(human_skeleton().index("left_elbow"), 60.0f));
  for (int part = 0; part < 15; ++part) {
    const bool moves = part == 5 || part == 7;  // left forearm, left hand
    EXPECT_EQ(!box(fine, fine_elbow.vertices, part).isApprox(box(fine, fine_body.vertices, part), 1e-6f), moves) << "part " << part;
  }
}

TEST_F(BoxFigureTest, EveryJointOfAPartMovesWithItsBox) {
  Pose pose = Pose::rest(human_skeleton());
  int turn = 0;
  for (const char* name : {"neck", "head", "spine2", "left_shoulder", "left_elbow", "right_hip", "right_knee", "left_ankle"}) {
    pose.rotations[static_cast<std::size_t>(human_skeleton().index(name))] =
        Eigen::AngleAxisf(0.3f + 0.1f * static_cast<float>(turn++), Eigen::Vector3f(1.0f, 2.0f, 0.5f).normalized()).toRotationMatrix();
  }
  for (const BoxLayout layout : {BoxLayout::coarse, BoxLayout::fine}) {
    const BoxFigureBody figure(base, layout);
    const ShapedBody body = figure.shaped(shape);
    const PosedBody posed = figure.posed(body, pose);
    const auto& parts = box_layout_parts(layout);
    for (std::size_t p = 0; p < parts.size(); ++p) {
      const Vertices rest_box = box(figure, body.vertices, static_cast<int>(p)), posed_box = box(figure, posed.vertices, static_cast<int>(p));
      for (const int joint : parts[p]) {
        for (const Eigen::Index corner : {Eigen::Index{0}, rest_box.rows() / 2, rest_box.rows() - 1}) {
          EXPECT_NEAR((body.joints.row(joint) - rest_box.row(corner)).norm(), (posed.joints.row(joint) - posed_box.row(corner)).norm(), 1e-5f)
              << box_layout_name(layout) << ": joint " << human_skeleton().name(static_cast<std::size_t>(joint)) << " leaves box " << p;
        }
      }
    }
  }
}

TEST_F(BoxFigureTest, TheVertexCountFollowsTheRequestAndBodySpecsNameTheFigure) {
  const BoxFigureBody figure(base, BoxLayout::coarse, 1000);
  EXPECT_NEAR(figure.vertex_count(), 1000, 250);
  const auto opened = open_body_model("fine-boxes:smpl:" + dir.path("smpl.npz").string(), 900);
  EXPECT_NEAR(opened->vertex_count(), 900, 300);
  EXPECT_NE(opened->description().find("fine-boxes:"), std::string::npos);
  const std::string message = test::error_message<InvalidInputError>([] { open_body_model("crates:makehuman", 900); });
  EXPECT_NE(message.find("boxes:BODY"), std::string::npos) << message;
}

}  // namespace
}  // namespace skinpose
