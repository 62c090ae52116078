// MakeHuman's own 163-bone skinning on the real data in ../shared (skipped when absent).
#include "skinpose/body/makehuman_native_skinning.h"

#include <cmath>
#include <numbers>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "skinpose/body/makehuman_body.h"
#include "skinpose/rig/skeleton.h"
#include "support/makehuman_suite.h"

namespace skinpose {
namespace {

class NativeSkinningTest : public test::MakeHumanSuite {
 protected:
  static double mean_distance(const Vertices& a, const Vertices& b) { return (a - b).rowwise().norm().mean(); }
};

TEST_F(NativeSkinningTest, RestPoseWithoutPerturbationLeavesTheBodyInPlace) {
  Random random(3);
  const ShapedBody body = body_->shaped(body_->sample_shape(random));
  ASSERT_EQ(body.bone_heads.rows(), 163);
  const PosedBody posed = body_->posed_natively(body, Pose::rest(human_skeleton()), 0.0f, random);
  EXPECT_LT((posed.vertices - body.vertices).cwiseAbs().maxCoeff(), 1e-5f);
  EXPECT_LT((posed.joints - body.joints).cwiseAbs().maxCoeff(), 1e-5f);
}

TEST_F(NativeSkinningTest, WhereFineBonesFollowTheirRegionsItIsOurLbs) {
  // Elbows and knees bent (no spine bend, no twist, no perturbation): every fine bone turns
  // with its region, and our 24-joint weights are the fine bones' weights summed per region,
  // so the native rig gives our LBS (the top-4 cut drops weight only where regions that do
  // not move here meet).
  Random random(5);
  const ShapedBody body = body_->shaped(body_->sample_shape(random));
  Pose pose = Pose::rest(human_skeleton());
  pose.rotations[human_skeleton().index("left_elbow")] = rotation_from_euler_degrees({0, -90, 0});
  pose.rotations[human_skeleton().index("right_knee")] = rotation_from_euler_degrees({80, 0, 0});
  const PosedBody lbs = body_->posed(body, pose);
  const PosedBody native = body_->posed_natively(body, pose, 0.0f, random);
  for (const char* joint : {"left_wrist", "left_hand", "right_ankle", "right_foot", "head"}) {
    const int j = human_skeleton().index(joint);
    EXPECT_LT((native.joints.row(j) - lbs.joints.row(j)).norm(), 2e-3f) << joint;
  }
  EXPECT_LT(mean_distance(native.vertices, lbs.vertices), 1e-5);
}

TEST_F(NativeSkinningTest, SpineBendIsSpreadOverTheVertebrae) {
  // spine1's bend is shared by spine04 and spine03: the chest ends up turned as far as with
  // one pivot (the neck keeps its direction from spine3), but lower, on a curve.
  Random random(9);
  const ShapedBody body = body_->shaped(body_->sample_shape(random));
  Pose pose = Pose::rest(human_skeleton());
  pose.rotations[human_skeleton().index("spine1")] = rotation_from_euler_degrees({40, 0, 0});
  const PosedBody lbs = body_->posed(body, pose);
  const PosedBody native = body_->posed_natively(body, pose, 0.0f, random);
  const int spine3 = human_skeleton().index("spine3"), head = human_skeleton().index("head");
  const Eigen::Vector3f lbs_neck = (lbs.joints.row(head) - lbs.joints.row(spine3)).normalized();
  const Eigen::Vector3f native_neck = (native.joints.row(head) - native.joints.row(spine3)).normalized();
  EXPECT_GT(lbs_neck.dot(native_neck), std::cos(2.0 * std::numbers::pi / 180.0));
  EXPECT_GT((native.joints.row(spine3) - lbs.joints.row(spine3)).norm(), 2e-3f);
}

TEST_F(NativeSkinningTest, WristTwistIsSharedWithTheForearm) {
  // A pronation of the hand: with our LBS the forearm's middle stays put; natively its twist
  // bone takes half, so the forearm's skin turns too while the hand ends where it was.
  Random random(11);
  const ShapedBody body = body_->shaped(body_->sample_shape(random));
  const int elbow = human_skeleton().index("left_elbow"), wrist = human_skeleton().index("left_wrist");
  const Eigen::Vector3f axis = (body.joints.row(wrist) - body.joints.row(elbow)).normalized();
  Pose pose = Pose::rest(human_skeleton());
  pose.rotations[wrist] = Eigen::AngleAxisf(1.4f, axis).toRotationMatrix();
  const PosedBody lbs = body_->posed(body, pose);
  const PosedBody native = body_->posed_natively(body, pose, 0.0f, random);
  // The hand ends where it was, up to the few millimetres by which MakeHuman's wrist sits off
  // the forearm twist bone's axis.
  EXPECT_LT((native.joints.row(human_skeleton().index("left_hand")) - lbs.joints.row(human_skeleton().index("left_hand"))).norm(), 5e-3f);
  double forearm_moved_lbs = 0, forearm_moved_native = 0;
  int forearm = 0;
  const Eigen::Vector3f middle = 0.5f * (body.joints.row(elbow) + body.joints.row(wrist));
  for (Eigen::Index v = 0; v < body.vertices.rows(); ++v) {
    if ((body.vertices.row(v).transpose() - middle).norm() > 0.06f) continue;
    ++forearm;
    forearm_moved_lbs += (lbs.vertices.row(v) - body.vertices.row(v)).norm();
    forearm_moved_native += (native.vertices.row(v) - body.vertices.row(v)).norm();
  }
  ASSERT_GT(forearm, 20);
  EXPECT_GT(forearm_moved_native, 3.0 * forearm_moved_lbs + 1e-3 * forearm);
}

TEST_F(NativeSkinningTest, PerturbationsAreDeterministicAndBounded) {
  Random shapes(13);
  const ShapedBody body = body_->shaped(body_->sample_shape(shapes));
  Random a(21), b(21), c(22);
  const PosedBody first = body_->posed_natively(body, Pose::rest(human_skeleton()), 10.0f, a);
  const PosedBody again = body_->posed_natively(body, Pose::rest(human_skeleton()), 10.0f, b);
  const PosedBody other = body_->posed_natively(body, Pose::rest(human_skeleton()), 10.0f, c);
  EXPECT_EQ(first.vertices, again.vertices);
  EXPECT_GT(mean_distance(first.vertices, other.vertices), 1e-3);
  // 163 chained turns of at most 10° each still keep the body roughly in place (< 30 cm).
  EXPECT_LT(mean_distance(first.vertices, body.vertices), 0.3);
}

}  // namespace
}  // namespace skinpose
