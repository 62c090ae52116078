#include "skinpose/body/quadruped_body.h"

#include <map>
#include <set>

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "skinpose/body/quadruped_poses.h"
#include "skinpose/mesh/geometry.h"
#include "skinpose/mesh/orientation.h"
#include "skinpose/mesh/topology.h"
#include "skinpose/util/error.h"
#include "skinpose/util/random.h"

namespace skinpose {
namespace {

class QuadrupedTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { body_ = new QuadrupedBody(1000); }
  static void TearDownTestSuite() { delete body_; }
  static const QuadrupedBody& body() { return *body_; }

  static Mesh mesh_of(const Vertices& vertices) {
    Mesh mesh;
    mesh.vertices = vertices;
    mesh.triangles = body().triangles();
    return mesh;
  }

 private:
  static inline QuadrupedBody* body_ = nullptr;
};

TEST(QuadrupedSkeleton, HasEveryPartTheIssueNamesAndMirrors) {
  const Skeleton& s = quadruped_skeleton();
  EXPECT_EQ(s.family(), "quadruped");
  for (const char* joint : {"pelvis", "spine4", "neck2", "head", "jaw", "left_ear", "right_front_foot", "left_back_leg3", "tail5"}) {
    EXPECT_TRUE(s.find(joint).has_value()) << joint;
  }
  EXPECT_EQ(s.joint_count(), 32);
  EXPECT_EQ(s.name(s.parent(s.index("left_front_leg1"))), "spine4");
  EXPECT_EQ(s.name(s.parent(s.index("right_back_leg1"))), "pelvis");
  EXPECT_EQ(s.name(s.parent(s.index("tail1"))), "pelvis");
  EXPECT_EQ(s.name(s.parent(s.index("jaw"))), "head");
  EXPECT_EQ(s.mirrored(s.index("left_back_foot")), s.index("right_back_foot"));
  for (int j = 0; j < s.joint_count(); ++j) {
    if (s.parent(j) >= 0) EXPECT_EQ(s.parent(s.mirrored(j)), s.mirrored(s.parent(j)));
  }
}

TEST(QuadrupedSkeleton, FramesFollowTheRestConventions) {
  Random random(5);
  for (int i = 0; i < 20; ++i) {
    const QuadrupedFrame frame = quadruped_frame(sample_quadruped_shape(random, i % 2 == 0));
    const Skeleton& s = quadruped_skeleton();
    const auto at = [&](const char* name) -> Eigen::Vector3f { return frame.joints.row(s.index(name)).transpose(); };
    EXPECT_GT(at("head").z(), at("pelvis").z());                   // facing +Z
    EXPECT_GT(at("left_front_leg1").x(), 0.0f);                   // left at +X
    EXPECT_NEAR(at("left_front_leg1").x(), -at("right_front_leg1").x(), 1e-6f);
    EXPECT_GT(at("pelvis").y(), at("left_back_foot").y());        // Y up, legs below
    EXPECT_LT(frame.bones[static_cast<std::size_t>(s.index("left_back_foot"))].end.y(), 0.1f);  // hooves near the ground
  }
  QuadrupedShape broken = mean_quadruped_shape();
  broken[kSpeciesCount] = 5.0f;
  EXPECT_THROW(quadruped_frame(broken), InvalidInputError);
}

TEST(QuadrupedSkeleton, HeldOutShapesAreDeerAndTrainingNeverDrawsOne) {
  Random random(11);
  for (int i = 0; i < 200; ++i) {
    EXPECT_EQ(sample_quadruped_shape(random, false)[static_cast<std::size_t>(Species::deer)], 0.0f);
    EXPECT_GE(sample_quadruped_shape(random, true)[static_cast<std::size_t>(Species::deer)], 0.6f);
  }
}

TEST_F(QuadrupedTest, TheTemplateIsOneClosedSurfaceAtTheAskedResolution) {
  const QuadrupedShape shape = mean_quadruped_shape();
  const ShapedBody mean = body().shaped({shape.begin(), shape.end()});
  const Mesh mesh = mesh_of(mean.vertices);
  EXPECT_NEAR(mesh.vertex_count(), 1000, 40);
  const EdgeIncidence incidence = edge_incidence(mesh.triangles);
  EXPECT_EQ(incidence.boundary_edges, 0);
  EXPECT_EQ(incidence.non_manifold_edges, 0);
  EXPECT_EQ(connected_components(mesh.vertex_count(), mesh.triangles).count, 1);
  EXPECT_EQ(body().skeleton(), quadruped_skeleton());
  EXPECT_EQ(body().vertex_weights().cols(), 4);
  for (Eigen::Index v = 0; v < body().vertex_weights().rows(); ++v) EXPECT_NEAR(body().vertex_weights().row(v).sum(), 1.0f, 1e-5f);
}

TEST_F(QuadrupedTest, ItsShapeTellsWhichWayItFacesOnAnyTurnAboutTheVertical) {
  Random random(31);
  for (int k = 0; k < 4; ++k) {
    const Mesh animal = mesh_of(body().shaped(k == 0 ? body().sample_shape(random) : body().sample_held_out_shape(random)).vertices);
    for (const auto& [degrees, front] : {std::pair{0.0f, Axis::positive_z}, {90.0f, Axis::positive_x}, {180.0f, Axis::negative_z}, {-90.0f, Axis::negative_x}}) {
      Mesh turned = animal;
      const Eigen::Matrix3f turn = Eigen::AngleAxisf(degrees * 3.14159265f / 180.0f, Eigen::Vector3f::UnitY()).toRotationMatrix();
      turned.vertices = animal.vertices * turn.transpose();
      const Orientation found = detect_orientation(turned, Stance::four_legged);
      EXPECT_EQ(axis_name(found.up) + axis_name(found.front), "+y" + axis_name(front)) << "shape " << k << ", " << degrees << "°: " << found.evidence;
    }
  }
}

TEST_F(QuadrupedTest, ShapesChangeTheBodyContinuouslyAndKeepItsTopology) {
  Random random(3);
  const std::vector<float> a = body().sample_shape(random);
  std::vector<float> b = a;
  b[kSpeciesCount + 1] *= 1.01f;  // legs 1 % longer
  const ShapedBody sa = body().shaped(a), sb = body().shaped(b);
  const float height = sa.vertices.col(1).maxCoeff() - sa.vertices.col(1).minCoeff();
  EXPECT_GT((sb.vertices - sa.vertices).rowwise().norm().maxCoeff(), 1e-4f * height);
  EXPECT_LT((sb.vertices - sa.vertices).rowwise().norm().maxCoeff(), 0.03f * height);
  // The surface stays in one piece and free of degenerate triangles for every sampled shape.
  for (int i = 0; i < 10; ++i) {
    const Mesh mesh = mesh_of(body().shaped(body().sample_held_out_shape(random)).vertices);
    EXPECT_TRUE(mesh.vertices.allFinite());
    EXPECT_EQ(count_degenerate_triangles(mesh), 0);
  }
  EXPECT_EQ(body().shape_from_json(body().shape_to_json(a)), a);
  EXPECT_THROW(body().shaped({1.0f, 2.0f}), InvalidInputError);
}

TEST_F(QuadrupedTest, TheRestPoseKeepsTheBodyAndTheNativeSkinningIsAnotherOne) {
  Random random(8);
  const ShapedBody shaped = body().shaped(body().sample_shape(random));
  const PosedBody rest = body().posed(shaped, Pose::rest(quadruped_skeleton()));
  EXPECT_TRUE(rest.vertices.isApprox(shaped.vertices, 1e-6f));
  const Pose pose = gait_pose(Gait::trot, 0.3);
  Random turns(1);
  const PosedBody lbs = body().posed(shaped, pose), native = body().posed_natively(shaped, pose, 0.0f, turns);
  EXPECT_TRUE(lbs.joints.isApprox(native.joints, 1e-5f));  // the same joints, other weights
  EXPECT_GT((lbs.vertices - native.vertices).rowwise().norm().maxCoeff(), 0.005f);
}

TEST(QuadrupedPoses, GaitsCycleAndEveryClassIsDrawn) {
  for (const Gait gait : {Gait::walk, Gait::trot, Gait::canter, Gait::gallop}) {
    const Pose start = gait_pose(gait, 0.0), end = gait_pose(gait, 1.0), half = gait_pose(gait, 0.5);
    for (int j = 0; j < start.joint_count(); ++j) EXPECT_TRUE(start.rotations[j].isApprox(end.rotations[j], 1e-5f));
    const int left_front = quadruped_skeleton().index("left_front_leg1");
    EXPECT_FALSE(start.rotations[left_front].isApprox(half.rotations[left_front], 1e-3f));
  }
  Random random(2);
  std::map<std::string, int> training, held_out;
  for (int i = 0; i < 400; ++i) {
    std::string source;
    const Pose pose = sample_quadruped_pose(random, false, &source);
    ASSERT_EQ(pose.joint_count(), quadruped_skeleton().joint_count());
    ++training[source];
    sample_quadruped_pose(random, true, &source);
    ++held_out[source];
  }
  for (const char* name : {"random", "walk", "trot", "canter", "lying", "lying on its side", "sitting", "rearing"}) EXPECT_GT(training[name], 5) << name;
  EXPECT_EQ(training.count("gallop"), 0u);
  EXPECT_GT(held_out["gallop"], 150);
  EXPECT_EQ(held_out.count("walk") + held_out.count("random"), 0u);
}

}  // namespace
}  // namespace skinpose
