#include "skinpose/rig/skinning_fit.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "skinpose/rig/lbs.h"
#include "support/test_meshes.h"

namespace skinpose {
namespace {

Eigen::Matrix4f rigid(float angle, const Eigen::Vector3f& axis, const Eigen::Vector3f& shift) {
  Eigen::Matrix4f a = Eigen::Matrix4f::Identity();
  a.topLeftCorner<3, 3>() = Eigen::AngleAxisf(angle, axis.normalized()).toRotationMatrix();
  a.topRightCorner<3, 1>() = shift;
  return a;
}

TEST(SkinningFit, RecoversTheTransformsThatMadeTheDeformation) {
  // A grid split in two halves, each bound rigidly to one joint; the middle column blends.
  const Mesh mesh = test::grid(9, 9);
  const Transforms truth = {rigid(0.3f, {0, 0, 1}, {0.1f, 0, 0}), rigid(-0.8f, {1, 1, 0}, {0, 0.5f, 0.2f})};
  JointIndices joints(mesh.vertex_count(), 2);
  JointWeights weights(mesh.vertex_count(), 2);
  for (int v = 0; v < mesh.vertex_count(); ++v) {
    const float x = mesh.vertices(v, 0);
    const float w = x < 0.45f ? 1.0f : x > 0.55f ? 0.0f : 0.5f;
    joints.row(v) << 0, 1;
    weights.row(v) << w, 1.0f - w;
  }
  const Vertices deformed = skin_vertices(mesh.vertices, joints, weights, truth);
  // Only the fully bound vertices define a rigid motion exactly; give the fit just those.
  std::vector<int> rigid_rows;
  for (int v = 0; v < mesh.vertex_count(); ++v) if (weights(v, 0) != 0.5f) rigid_rows.push_back(v);
  Vertices rest(rigid_rows.size(), 3), moved(rigid_rows.size(), 3);
  JointIndices j(rigid_rows.size(), 2);
  JointWeights w(rigid_rows.size(), 2);
  for (std::size_t i = 0; i < rigid_rows.size(); ++i) {
    rest.row(i) = mesh.vertices.row(rigid_rows[i]), moved.row(i) = deformed.row(rigid_rows[i]);
    j.row(i) = joints.row(rigid_rows[i]), w.row(i) = weights.row(rigid_rows[i]);
  }
  const Transforms fitted = fit_joint_transforms(rest, moved, j, w, {-1, 0});
  for (int k = 0; k < 2; ++k) EXPECT_TRUE(fitted[k].isApprox(truth[k], 1e-4f)) << k << "\n" << fitted[k];
}

TEST(SkinningFit, AnArticulatedFitRecoversTheRotationsOfAJointTreeAndKeepsItJoined) {
  // The ellipsoid body, each ellipsoid bound rigidly to one joint, posed by articulated LBS.
  const Mesh body = test::skinned_ellipsoid_body();
  const Skin& skin = *body.skin;
  const JointPositions joints = test::standing_skeleton();
  std::vector<Eigen::Matrix3f> local;
  for (int j = 0; j < skin.joint_count(); ++j) {
    local.push_back(Eigen::AngleAxisf(0.05f * static_cast<float>(j % 7) - 0.15f, Eigen::Vector3f(1.0f, 0.3f * static_cast<float>(j % 3), 0.5f).normalized())
                        .toRotationMatrix());
  }
  const Eigen::Vector3f translation(0.1f, -0.2f, 0.3f);
  const Transforms truth = skinning_transforms(joints, skin.joint_parents, local, translation);
  const Vertices posed = skin_vertices(body.vertices, skin.vertex_joints, skin.vertex_weights, truth);
  const ArticulatedPose fitted = fit_articulated_pose(body.vertices, posed, skin.vertex_joints, skin.vertex_weights, joints, skin.joint_parents);
  // Every joint with its own points turns as it did; the head's and the hands' tips carry no
  // points of their own in this body and follow their parents.
  const Transforms again = skinning_transforms(joints, skin.joint_parents, fitted.local_rotations, fitted.translation);
  const Vertices replayed = skin_vertices(body.vertices, skin.vertex_joints, skin.vertex_weights, again);
  EXPECT_LT((replayed - posed).rowwise().norm().maxCoeff(), 1e-4f);
  EXPECT_TRUE(fitted.translation.isApprox(translation, 1e-4f)) << fitted.translation.transpose();
}

TEST(SkinningFit, AJointWithoutPointsFollowsItsParent) {
  const Mesh mesh = test::grid(4, 4);
  const Transforms truth = {rigid(0.5f, {0, 1, 0}, {1, 2, 3})};
  JointIndices joints = JointIndices::Zero(mesh.vertex_count(), 1);
  JointWeights weights = JointWeights::Ones(mesh.vertex_count(), 1);
  const Vertices deformed = skin_vertices(mesh.vertices, joints, weights, truth);
  const Transforms fitted = fit_joint_transforms(mesh.vertices, deformed, joints, weights, {-1, 0, 1});
  ASSERT_EQ(fitted.size(), 3u);
  EXPECT_TRUE(fitted[2].isApprox(fitted[0], 1e-6f));
  EXPECT_TRUE(fitted[0].isApprox(truth[0], 1e-4f));
}

}  // namespace
}  // namespace skinpose
