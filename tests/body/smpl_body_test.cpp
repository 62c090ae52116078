#include "skinpose/body/smpl_body.h"

#include <numbers>

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "skinpose/util/error.h"
#include "support/expect_error.h"
#include "support/synthetic_smpl.h"
#include "support/test_meshes.h"

namespace skinpose {
namespace {

class SyntheticSmpl : public ::testing::Test {
 protected:
  test::ScratchDir dir;
  std::map<std::string, NpyArray> arrays = test::synthetic_smpl_arrays();
  std::filesystem::path path = test::write_synthetic_smpl(dir.path("smpl.npz"));
  const int n = test::kSyntheticSmplVertices;

  double shaped_coordinate(int v, int c, const std::vector<float>& betas) const {
    double value = arrays.at("v_template").values[v * 3 + c];
    for (int b = 0; b < test::kSyntheticSmplBetas; ++b) value += arrays.at("shapedirs").values[(v * 3 + c) * test::kSyntheticSmplBetas + b] * betas[b];
    return value;
  }
};

TEST_F(SyntheticSmpl, ShapeAndJointsMatchHandComputation) {
  const SmplBody body(path);
  EXPECT_EQ(body.vertex_count(), n);
  EXPECT_EQ(body.beta_count(), 4);
  const std::vector<float> betas = {1.5f, -0.5f, 2.0f, 0.25f};
  const ShapedBody shaped = body.shaped(betas);
  for (int v = 0; v < n; ++v) {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(shaped.vertices(v, c), shaped_coordinate(v, c, betas), 1e-6);
  }
  for (int j = 0; j < 24; ++j) {
    for (int c = 0; c < 3; ++c) {
      double mean = 0.0;
      for (int k = 0; k < 6; ++k) mean += shaped_coordinate(6 * j + k, c, betas) / 6.0;
      EXPECT_NEAR(shaped.joints(j, c), mean, 1e-6);
    }
  }
}

TEST_F(SyntheticSmpl, RestPoseReproducesTheShapedMesh) {
  const SmplBody body(path);
  const ShapedBody shaped = body.shaped({0.3f, 0.1f, -0.2f, 0.0f});
  const PosedBody posed = body.posed(shaped, Pose::rest(human_skeleton()));
  EXPECT_TRUE(posed.vertices.isApprox(shaped.vertices, 1e-6f));
  EXPECT_TRUE(posed.joints.isApprox(shaped.joints, 1e-6f));
}

TEST_F(SyntheticSmpl, ElbowRotationWithPoseBlendShapesMatchesHandComputation) {
  const SmplBody body(path);
  const ShapedBody shaped = body.shaped({0, 0, 0, 0});
  const int elbow = human_skeleton().index("left_elbow");
  const int wrist = human_skeleton().index("left_wrist");
  Pose pose = Pose::rest(human_skeleton());
  const Eigen::Matrix3f r = Eigen::AngleAxisf(std::numbers::pi_v<float> / 2, Eigen::Vector3f::UnitZ()).toRotationMatrix();
  pose.rotations[elbow] = r;
  const PosedBody posed = body.posed(shaped, pose);
  // The pose blend shape of vertex v: posedirs · vec(R_elbow − I), by hand.
  auto corrected = [&](int v) {
    Eigen::Vector3d result = shaped.vertices.row(v).transpose().cast<double>();
    for (int c = 0; c < 3; ++c) {
      for (int a = 0; a < 3; ++a) {
        for (int b = 0; b < 3; ++b) {
          const double feature = r(a, b) - (a == b ? 1.0 : 0.0);
          result[c] += arrays.at("posedirs").values[(v * 3 + c) * 207 + (elbow - 1) * 9 + a * 3 + b] * feature;
        }
      }
    }
    return Eigen::Vector3f(result.cast<float>());
  };
  // Wrist vertices: weighted 0.7 wrist + 0.3 elbow, and both transforms rotate about the elbow.
  const Eigen::Vector3f pivot = shaped.joints.row(elbow).transpose();
  for (int k = 0; k < 6; ++k) {
    const int v = 6 * wrist + k;
    const Eigen::Vector3f expected = r * (corrected(v) - pivot) + pivot;
    EXPECT_TRUE(posed.vertices.row(v).transpose().isApprox(expected, 1e-5f)) << v;
  }
  // The other arm is not rotated: only its pose blend shape applies.
  const int right_wrist = human_skeleton().index("right_wrist");
  EXPECT_TRUE(posed.vertices.row(6 * right_wrist).transpose().isApprox(corrected(6 * right_wrist), 1e-6f));
  EXPECT_TRUE(posed.joints.row(wrist).isApprox((r * (shaped.joints.row(wrist).transpose() - pivot) + pivot).transpose(), 1e-5f));
}

TEST_F(SyntheticSmpl, RigWeightsAreTopFourRenormalised) {
  const SmplBody body(path);
  EXPECT_EQ(body.vertex_weights().cols(), 4);
  for (int v = 0; v < n; ++v) EXPECT_NEAR(body.vertex_weights().row(v).sum(), 1.0f, 1e-6f);
  EXPECT_FLOAT_EQ(body.vertex_weights()(6 * 5, 0), 0.7f);
  EXPECT_EQ(body.vertex_joints()(6 * 5, 0), 5);
  EXPECT_EQ(body.vertex_joints()(6 * 5, 1), 2);  // the parent of right_knee is right_hip
}

TEST_F(SyntheticSmpl, ShapeJsonRoundTrip) {
  const SmplBody body(path, 0, 1.0f);
  Random random(9);
  const std::vector<float> betas = body.sample_shape(random);
  for (const float beta : betas) EXPECT_LE(std::abs(beta), 1.0f);
  EXPECT_EQ(body.shape_from_json(body.shape_to_json(betas)), betas);
  EXPECT_THROW(body.shape_from_json(nlohmann::json{{"betas", {1.0}}}), InvalidInputError);
}

TEST_F(SyntheticSmpl, WrongLayoutsAreNamed) {
  auto broken = arrays;
  broken.erase("posedirs");
  write_npz(dir.path("no_posedirs.npz"), broken);
  EXPECT_EQ(test::error_message<InvalidInputError>([&] { SmplBody(dir.path("no_posedirs.npz")); }),
            dir.path("no_posedirs.npz").string() + ": SMPL model has no 'posedirs' array");
  broken = arrays;
  broken["kintree_table"].values[5] = 0;  // right_knee attached to the pelvis
  write_npz(dir.path("tree.npz"), broken);
  EXPECT_THROW(SmplBody(dir.path("tree.npz")), InvalidInputError);
  EXPECT_THROW(SmplBody(dir.write("junk.npz", "not a zip")), ParseError);
  EXPECT_THROW(SmplBody(dir.path("missing.npz")), IoError);
}

}  // namespace
}  // namespace skinpose

namespace skinpose {
namespace {

TEST(SyntheticSmal, ASmalFileBringsItsSkeletonAndIsTurnedIntoOurAxes) {
  test::ScratchDir dir;
  const SmplBody body(test::write_synthetic_smal(dir.path("smal.npz")), 0, 2.0f, SmplLayout::smal);
  const Skeleton& s = body.skeleton();
  EXPECT_EQ(s.family(), "smal");
  ASSERT_EQ(s.joint_count(), 33);
  EXPECT_EQ(s.name(16), "head");
  EXPECT_EQ(s.name(32), "mouth");
  EXPECT_EQ(s.mirrored(s.index("left_back_foot")), s.index("right_back_foot"));
  const ShapedBody shaped = body.shaped(std::vector<float>(test::kSyntheticSmplBetas, 0.0f));
  const auto at = [&](const char* name) -> Eigen::Vector3f { return shaped.joints.row(s.index(name)).transpose(); };
  EXPECT_GT(at("head").z() - at("pelvis").z(), 0.2f);                  // the file faced −X: now +Z
  EXPECT_GT(at("spine").y(), at("left_front_foot").y() + 0.3f);       // the file stood on Z: now Y
  EXPECT_GT(at("left_front_leg1").x(), 0.05f);                        // the character's left at +X
  EXPECT_TRUE(body.posed(shaped, Pose::rest(s)).vertices.isApprox(shaped.vertices, 1e-6f));  // no posedirs: nothing added at rest
  Random random(1);
  std::string source;
  const std::optional<Pose> pose = body.sample_own_pose(random, false, &source);
  ASSERT_TRUE(pose.has_value());
  EXPECT_EQ(pose->joint_count(), 33);
  EXPECT_EQ(source, "random");
  EXPECT_FALSE(body.posed(shaped, *pose).vertices.isApprox(shaped.vertices, 1e-3f));
  EXPECT_NE(body.description().find("33 joints"), std::string::npos);
}

TEST(SyntheticSmal, SidesAreNamedByWhereTheyAre) {
  test::ScratchDir dir;
  const SmplBody body(test::write_synthetic_smal(dir.path("swapped.npz"), true), 0, 2.0f, SmplLayout::smal);
  const ShapedBody shaped = body.shaped(std::vector<float>(test::kSyntheticSmplBetas, 0.0f));
  EXPECT_GT(shaped.joints(body.skeleton().index("left_front_leg1"), 0), 0.05f);
  EXPECT_LT(shaped.joints(body.skeleton().index("right_back_leg1"), 0), -0.05f);
}

TEST(SyntheticSmal, ATreeOfTheWrongSizeIsRefused) {
  test::ScratchDir dir;
  std::map<std::string, NpyArray> arrays = test::synthetic_smal_arrays();
  arrays["kintree_table"].shape[1] = 12;
  arrays["kintree_table"].values.resize(24);
  write_npz(dir.path("small.npz"), arrays);
  EXPECT_THROW(SmplBody(dir.path("small.npz"), 0, 2.0f, SmplLayout::smal), InvalidInputError);
  EXPECT_THROW(SmplBody(test::write_synthetic_smal(dir.path("smal.npz")), 0, 2.0f, SmplLayout::smpl), InvalidInputError);  // not SMPL's tree
}

}  // namespace
}  // namespace skinpose
