#include "skinpose/body/proportions.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "skinpose/body/quadruped_body.h"
#include "skinpose/body/quadruped_skeleton.h"
#include "skinpose/body/smpl_body.h"
#include "skinpose/mesh/geometry.h"
#include "support/synthetic_smpl.h"
#include "support/test_meshes.h"

namespace skinpose {
namespace {

class ProportionsTest : public ::testing::Test {
 protected:
  test::ScratchDir dir;
  SmplBody model{test::write_synthetic_smpl(dir.path("smpl.npz"))};
  ShapedBody body = model.shaped(std::vector<float>(test::kSyntheticSmplBetas, 0.0f));
};

TEST_F(ProportionsTest, NaturalProportionsKeepTheBody) {
  const ShapedBody same = restyled(body, Proportions::natural(human_skeleton().joint_count()), human_skeleton().joint_parents(), model.vertex_joints(), model.vertex_weights());
  EXPECT_TRUE(same.vertices.isApprox(body.vertices, 1e-6f));
  EXPECT_TRUE(same.joints.isApprox(body.joints, 1e-6f));
}

TEST_F(ProportionsTest, EachRegionScalesAboutItsJointAndChildrenFollowTheScaledBone) {
  Proportions proportions = Proportions::natural(human_skeleton().joint_count());
  const int left_hip = human_skeleton().index("left_hip"), left_knee = human_skeleton().index("left_knee");
  const int left_ankle = human_skeleton().index("left_ankle"), head = human_skeleton().index("head");
  proportions.scales[left_hip] = 0.5f;  // a thigh of half the length and girth
  proportions.scales[head] = 2.0f;
  // Every vertex weighted wholly to one joint, so each moves exactly as its joint's region.
  const JointIndices joints = JointIndices::NullaryExpr(model.vertex_count(), 1, [](Eigen::Index v, Eigen::Index) { return static_cast<std::int32_t>(v % human_skeleton().joint_count()); });
  const JointWeights weights = JointWeights::Ones(model.vertex_count(), 1);
  const ShapedBody out = restyled(body, proportions, human_skeleton().joint_parents(), joints, weights);
  const Eigen::RowVector3f thigh = body.joints.row(left_knee) - body.joints.row(left_hip);
  EXPECT_TRUE(out.joints.row(left_knee).isApprox(body.joints.row(left_hip) + 0.5f * thigh, 1e-6f));
  // The shin keeps its length and moves with the knee.
  EXPECT_TRUE((out.joints.row(left_ankle) - out.joints.row(left_knee)).isApprox(body.joints.row(left_ankle) - body.joints.row(left_knee), 1e-5f));
  for (Eigen::Index v = 0; v < model.vertex_count(); ++v) {
    const int j = joints(v, 0);
    const Eigen::RowVector3f expected = out.joints.row(j) + proportions.scales[j] * (body.vertices.row(v) - body.joints.row(j));
    EXPECT_TRUE(out.vertices.row(v).isApprox(expected, 1e-5f)) << v;
  }
  // The head's region doubles about the head joint, which stays where the neck puts it.
  EXPECT_TRUE(out.joints.row(head).isApprox(body.joints.row(head), 1e-6f));
}

TEST_F(ProportionsTest, AThickenedLimbKeepsItsLengthAndWidensAcrossItsBoneOnly) {
  Proportions proportions = Proportions::natural(human_skeleton().joint_count());
  proportions.thickness.assign(proportions.scales.size(), 1.0f);
  const int left_hip = human_skeleton().index("left_hip"), left_knee = human_skeleton().index("left_knee");
  proportions.scales[left_hip] = 0.8f;
  proportions.thickness[left_hip] = 2.0f;  // a short thigh twice as thick for its length
  const JointIndices joints = JointIndices::Constant(model.vertex_count(), 1, left_hip);
  const JointWeights weights = JointWeights::Ones(model.vertex_count(), 1);
  const ShapedBody out = restyled(body, proportions, human_skeleton().joint_parents(), joints, weights);
  const Eigen::RowVector3f thigh = body.joints.row(left_knee) - body.joints.row(left_hip);
  EXPECT_TRUE(out.joints.row(left_knee).isApprox(body.joints.row(left_hip) + 0.8f * thigh, 1e-6f));
  const Eigen::RowVector3f axis = thigh.normalized();
  for (Eigen::Index v = 0; v < model.vertex_count(); ++v) {
    const Eigen::RowVector3f before = body.vertices.row(v) - body.joints.row(left_hip), after = out.vertices.row(v) - out.joints.row(left_hip);
    const Eigen::RowVector3f before_across = before - before.dot(axis) * axis, after_across = after - after.dot(axis) * axis;
    EXPECT_NEAR(after.dot(axis), 0.8f * before.dot(axis), 1e-5f) << v;
    EXPECT_TRUE(after_across.isApprox(1.6f * before_across, 1e-4f) || before_across.norm() < 1e-6f) << v;
  }
  // A joint with several children (the pelvis) has no one bone: thickness leaves it as scaled.
  const JointPositions axes = bone_axes(body.joints, human_skeleton().joint_parents());
  EXPECT_EQ(axes.row(human_skeleton().index("pelvis")).norm(), 0.0f);
  EXPECT_NEAR(axes.row(human_skeleton().index("left_foot")).norm(), 1.0f, 1e-6f);  // a leaf: from its parent
}

TEST(Proportions, ThicknessIsDrawnForLimbsOnlyAndLeavesTheScalesAsDrawnWithout) {
  for (const Skeleton* skeleton : {&human_skeleton(), &quadruped_skeleton()}) {
    Random with(9), without(9);
    const float max = 2.0f;
    for (int draw = 0; draw < 200; ++draw) {
      const Proportions thick = sample_proportions(with, *skeleton, 1.6f, max);
      const Proportions plain = sample_proportions(without, *skeleton, 1.6f);
      EXPECT_EQ(thick.scales, plain.scales);
      EXPECT_TRUE(plain.thickness.empty());
      ASSERT_EQ(thick.thickness.size(), thick.scales.size());
      for (const ScaledPart& part : scaled_parts(*skeleton)) {
        for (const std::string& joint : part.joints) {
          const int j = skeleton->index(joint);
          const float t = thick.thickness[j];
          if (!part.limb) {
            EXPECT_EQ(t, 1.0f) << joint;
            continue;
          }
          EXPECT_GE(t, 1.0f / std::sqrt(max) - 1e-6f) << joint;
          EXPECT_LE(t, max + 1e-6f) << joint;
          EXPECT_EQ(t, thick.thickness[skeleton->mirrored(j)]) << joint;
        }
      }
      without = with;  // the next draws start alike again
    }
  }
  EXPECT_TRUE(std::any_of(scaled_parts(human_skeleton()).begin(), scaled_parts(human_skeleton()).end(), [](const ScaledPart& part) { return part.limb; }));
}

TEST(Proportions, DrawsStayInTheirRangesAndBothSidesAlike) {
  Random random(7);
  const float max = 1.6f;
  for (int draw = 0; draw < 300; ++draw) {
    const Proportions p = sample_proportions(random, human_skeleton(), max);
    for (int j = 0; j < human_skeleton().joint_count(); ++j) {
      if (j == human_skeleton().index("head")) {
        EXPECT_GE(p.scales[j], 1.0f / std::sqrt(max) - 1e-6f);
        EXPECT_LE(p.scales[j], max * max + 1e-6f);
      } else {
        EXPECT_GE(p.scales[j], 1.0f / (max * 1.05f) - 1e-6f);
        EXPECT_LE(p.scales[j], max * 1.05f + 1e-6f);
      }
      const int other = human_skeleton().mirrored(j);
      EXPECT_LE(std::abs(std::log(p.scales[j] / p.scales[other])), 2 * std::log(1.05) + 1e-6) << j;
    }
  }
}

TEST(Proportions, EveryJointOfAHumanOrQuadrupedIsInOnePartAndOtherSkeletonsHaveNone) {
  for (const Skeleton* skeleton : {&human_skeleton(), &quadruped_skeleton()}) {
    std::vector<int> parts_of(static_cast<std::size_t>(skeleton->joint_count()), 0);
    for (const ScaledPart& part : scaled_parts(*skeleton)) {
      for (const std::string& joint : part.joints) ++parts_of[static_cast<std::size_t>(skeleton->index(joint))];
    }
    for (int j = 0; j < skeleton->joint_count(); ++j) EXPECT_EQ(parts_of[static_cast<std::size_t>(j)], 1) << skeleton->family() << " " << skeleton->name(j);
  }
  const Skeleton other("smal", {"root", "left_leg", "right_leg"}, {-1, 0, 0});
  EXPECT_TRUE(scaled_parts(other).empty());
  Random random(3), untouched(3);
  EXPECT_EQ(sample_proportions(random, other, 1.6f).scales, std::vector<float>(3, 1.0f));
  EXPECT_EQ(random.uniform(0.0, 1.0), untouched.uniform(0.0, 1.0));  // nothing was drawn
}

TEST(Proportions, QuadrupedDrawsStayInTheirRangesAndBothSidesAlike) {
  const Skeleton& skeleton = quadruped_skeleton();
  Random random(11);
  const float max = 1.4f;
  float shortest_tail = 1.0f;
  for (int draw = 0; draw < 300; ++draw) {
    const Proportions p = sample_proportions(random, skeleton, max);
    for (const ScaledPart& part : scaled_parts(skeleton)) {
      for (const std::string& joint : part.joints) {
        const int j = skeleton.index(joint);
        EXPECT_GE(p.scales[j], std::pow(max, part.lowest) / 1.05f - 1e-6f) << joint;
        EXPECT_LE(p.scales[j], std::pow(max, part.highest) * 1.05f + 1e-6f) << joint;
        EXPECT_LE(std::abs(std::log(p.scales[j] / p.scales[skeleton.mirrored(j)])), 2 * std::log(1.05) + 1e-6) << joint;
      }
    }
    shortest_tail = std::min(shortest_tail, p.scales[skeleton.index("tail1")]);
  }
  EXPECT_LT(shortest_tail, 1.0f / (max * 1.05f));  // tails shorten further than any symmetric part
}

TEST(Proportions, ARestyledQuadrupedsBonesScaleByTheirJointsAndItsSurfaceStaysWhole) {
  const QuadrupedBody animal(1000);
  const Skeleton& skeleton = quadruped_skeleton();
  Random random(4);
  const ShapedBody body = animal.shaped(animal.sample_shape(random));
  for (int draw = 0; draw < 3; ++draw) {
    const Proportions proportions = sample_proportions(random, skeleton, 1.4f);
    const ShapedBody out = restyled(body, proportions, skeleton.joint_parents(), animal.vertex_joints(), animal.vertex_weights());
    for (int j = 1; j < skeleton.joint_count(); ++j) {
      const int p = skeleton.parent(j);
      const float length = (body.joints.row(j) - body.joints.row(p)).norm();
      EXPECT_NEAR((out.joints.row(j) - out.joints.row(p)).norm(), proportions.scales[p] * length, 1e-5f) << skeleton.name(j);
    }
    Mesh mesh;
    mesh.vertices = out.vertices;
    mesh.triangles = animal.triangles();
    EXPECT_TRUE(mesh.vertices.allFinite());
    EXPECT_EQ(count_degenerate_triangles(mesh), 0);
  }
}

}  // namespace
}  // namespace skinpose
