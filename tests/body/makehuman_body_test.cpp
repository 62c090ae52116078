// The MakeHuman body on the real data in ../shared (skipped with a message when absent).
#include "skinpose/body/makehuman_body.h"

#include <cmath>
#include <numbers>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "skinpose/rig/lbs.h"
#include "skinpose/util/error.h"
#include "support/expect_error.h"
#include "support/makehuman_suite.h"
#include "support/test_meshes.h"

namespace skinpose {
namespace {

class MakeHumanBodyTest : public test::MakeHumanSuite {
 protected:
  static float height_cm(const ShapedBody& body) { return 100.0f * (body.vertices.col(1).maxCoeff() - body.vertices.col(1).minCoeff()); }
  std::vector<float> shape_with(std::initializer_list<std::pair<const char*, float>> values) const {
    std::vector<float> shape = body_->shape_space().default_shape();
    for (const auto& [name, value] : values) shape[body_->shape_space().parameter_index(name)] = value;
    return shape;
  }
};

TEST_F(MakeHumanBodyTest, HeightsMatchTheReadmeMeasurements) {
  // MakeHuman's own combination rule gives these body-only heights (data README).
  EXPECT_NEAR(height_cm(body_->shaped(shape_with({}))), 165.9f, 0.15f);
  EXPECT_NEAR(height_cm(body_->shaped(shape_with({{"gender", 1.0f}}))), 173.0f, 0.15f);
  EXPECT_NEAR(height_cm(body_->shaped(shape_with({{"gender", 0.0f}}))), 159.0f, 0.15f);
  EXPECT_NEAR(height_cm(body_->shaped(shape_with({{"gender", 1.0f}, {"height", 0.25f}}))), 154.7f, 0.15f);
  EXPECT_NEAR(height_cm(body_->shaped(shape_with({{"age", 0.1875f}}))), 130.9f, 0.15f);
}

TEST_F(MakeHumanBodyTest, RestPoseReproducesTheShapedMeshExactly) {
  Random random(1);
  const ShapedBody shaped = body_->shaped(body_->sample_shape(random));
  const PosedBody posed = body_->posed(shaped, Pose::rest(human_skeleton()));
  EXPECT_EQ(posed.vertices, shaped.vertices);
  EXPECT_EQ(posed.joints, shaped.joints);
}

TEST_F(MakeHumanBodyTest, WeightsSumToOneWithAtMostFourInfluences) {
  EXPECT_EQ(body_->vertex_count(), kMakeHumanBodyVertexCount);
  ASSERT_EQ(body_->vertex_weights().cols(), 4);
  for (int v = 0; v < body_->vertex_count(); ++v) {
    EXPECT_NEAR(body_->vertex_weights().row(v).sum(), 1.0f, 1e-5f);
    EXPECT_GE(body_->vertex_weights().row(v).minCoeff(), 0.0f);
  }
  const WeightTruncation& truncation = body_->weight_truncation();
  EXPECT_LT(truncation.mean_dropped, 0.001);  // the top-4 cut loses little weight mass (measured 0.00027)
  EXPECT_LT(truncation.max_dropped, 0.15);   // measured 0.098
  EXPECT_GT(truncation.vertices_with_more_than_four, 0);  // the cut did something
}

TEST_F(MakeHumanBodyTest, LeftAndRightJointsMirrorOnTheSymmetricBody) {
  const ShapedBody body = body_->shaped(shape_with({}));
  for (int j = 0; j < human_skeleton().joint_count(); ++j) {
    const Eigen::RowVector3f mirrored_position = body.joints.row(human_skeleton().mirrored(j)).cwiseProduct(Eigen::RowVector3f(-1, 1, 1));
    EXPECT_LT((body.joints.row(j) - mirrored_position).norm(), 0.01f) << human_skeleton().name(j);
  }
  // Left is +X (the character's left, facing +Z).
  EXPECT_GT(body.joints(human_skeleton().index("left_hand"), 0), 0.4f);
}

/// Generalised winding number of a closed mesh around a point: 1 inside, 0 outside.
double winding_number(const Vertices& vertices, const Triangles& triangles, const Eigen::Vector3f& point) {
  double total = 0.0;
  for (Eigen::Index f = 0; f < triangles.rows(); ++f) {
    const Eigen::Vector3d a = (vertices.row(triangles(f, 0)).transpose() - point).cast<double>();
    const Eigen::Vector3d b = (vertices.row(triangles(f, 1)).transpose() - point).cast<double>();
    const Eigen::Vector3d c = (vertices.row(triangles(f, 2)).transpose() - point).cast<double>();
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    total += 2.0 * std::atan2(a.dot(b.cross(c)), la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb);
  }
  return total / (4.0 * std::numbers::pi);
}

TEST_F(MakeHumanBodyTest, JointsLieInsideTheBody) {
  Random random(7);
  for (int sample = 0; sample < 3; ++sample) {
    const ShapedBody body = body_->shaped(body_->sample_shape(random));
    for (int j = 0; j < human_skeleton().joint_count(); ++j) {
      EXPECT_GT(winding_number(body.vertices, body_->triangles(), body.joints.row(j).transpose()), 0.5) << human_skeleton().name(j);
    }
  }
}

TEST_F(MakeHumanBodyTest, NinetyDegreeElbowMovesTheHandAndNotTheFeet) {
  const ShapedBody body = body_->shaped(shape_with({}));
  const int elbow = human_skeleton().index("left_elbow"), wrist = human_skeleton().index("left_wrist");
  const Eigen::Vector3f forearm = body.joints.row(wrist) - body.joints.row(elbow);
  Pose pose = Pose::rest(human_skeleton());
  const Eigen::Vector3f axis = forearm.cross(Eigen::Vector3f::UnitZ()).normalized();  // a hinge across the forearm
  pose.rotations[elbow] = Eigen::AngleAxisf(std::numbers::pi_v<float> / 2, axis).toRotationMatrix();
  const PosedBody posed = body_->posed(body, pose);
  const float moved = (posed.joints.row(wrist) - body.joints.row(wrist)).norm();
  EXPECT_NEAR(moved, std::sqrt(2.0f) * forearm.norm(), 1e-4f);  // the chord of a quarter turn
  EXPECT_NEAR((posed.joints.row(wrist) - posed.joints.row(elbow)).norm(), forearm.norm(), 1e-5f);
  const int left_foot = human_skeleton().index("left_foot"), right_ankle = human_skeleton().index("right_ankle");
  EXPECT_EQ(posed.joints.row(left_foot), body.joints.row(left_foot));
  int foot_vertices = 0;
  for (int v = 0; v < body_->vertex_count(); ++v) {
    const int dominant = body_->vertex_joints()(v, 0);
    if (dominant != left_foot && dominant != right_ankle) continue;
    ++foot_vertices;
    EXPECT_EQ(posed.vertices.row(v), body.vertices.row(v));
  }
  EXPECT_GT(foot_vertices, 100);
}

TEST_F(MakeHumanBodyTest, TPoseFromTheLibraryLiftsWristsToShoulderHeight) {
  // The data README: applying tpose.bvh with LBS lifts the wrists to shoulder height.
  // 12 BVH files: 8 for training (tpose.bvh, sorted last, among them), 4 held out.
  ASSERT_EQ(body_->pose_library().size(), 8u);
  ASSERT_EQ(body_->held_out_poses().size(), 4u);
  const Pose& tpose = body_->pose_library().back();
  const ShapedBody body = body_->shaped(shape_with({}));
  const PosedBody posed = body_->posed(body, tpose);
  for (const char* side : {"left", "right"}) {
    const int shoulder = human_skeleton().index(std::string(side) + "_shoulder"), wrist = human_skeleton().index(std::string(side) + "_wrist");
    EXPECT_LT(body.joints(wrist, 1), body.joints(shoulder, 1) - 0.3f) << side;  // A-pose at rest: wrists well below
    EXPECT_NEAR(posed.joints(wrist, 1), posed.joints(shoulder, 1), 0.05f) << side;
  }
  // Upright: the head stays above the pelvis in every library pose.
  for (const Pose& pose : body_->pose_library()) {
    const PosedBody p = body_->posed(body, pose);
    EXPECT_GT(p.joints(human_skeleton().index("head"), 1), p.joints(0, 1));
  }
}

TEST(MakeHumanData, IncompleteFolderNamesTheMissingFile) {
  test::ScratchDir dir;
  std::filesystem::create_directories(dir.path("mh/mesh"));
  dir.write("mh/mesh/base.obj", "v 0 0 0\n");
  EXPECT_EQ(test::error_message<IoError>([&] { MakeHumanData data(dir.path("mh")); }),
            (dir.path("mh") / "rigs" / "default.mhskel").string() + ": no such file (MakeHuman data folder incomplete)");
  EXPECT_THROW(MakeHumanData(dir.path("nowhere")), IoError);
}

TEST(MakeHumanData, CorruptTargetIsAParseError) {
  test::ScratchDir dir;
  EXPECT_THROW(parse_morph_target("12 0.1 0.2\n", 100, "bad.target"), ParseError);
  EXPECT_THROW(parse_morph_target("500 0.1 0.2 0.3\n", 100, "range.target"), InvalidInputError);
  const MorphTarget target = parse_morph_target("# header\n3 .5 -.25 0\n7 1 2 3\n", 100, "ok.target");
  ASSERT_EQ(target.indices.size(), 2u);
  EXPECT_EQ(target.indices[1], 7);
  EXPECT_EQ(target.deltas[0], Eigen::Vector3f(0.5f, -0.25f, 0.0f));
  EXPECT_THROW(read_morph_target(dir.write("cut.target.gz", std::string("\x1f\x8b\x08\x00", 4)), 100), ParseError);
}

}  // namespace
}  // namespace skinpose
