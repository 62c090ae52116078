#include "skinpose/infer/skeleton_rig.h"

#include <cmath>

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "skinpose/infer/pose_transfer.h"
#include "skinpose/mesh/geometry.h"
#include "skinpose/rig/lbs.h"
#include "skinpose/rig/skeleton.h"
#include "support/test_meshes.h"
#include "support/tiny_forward_networks.h"

namespace skinpose {
namespace {

/// The skinned ellipsoid body (our own joint names) posed by `rotations` [J], its skin bound
/// to that pose as a reader binds a file's skin to the pose it shows.
Mesh posed_body(const std::vector<Eigen::Matrix3f>& rotations) {
  Mesh body = test::skinned_ellipsoid_body();
  const JointPositions rest = test::standing_skeleton();
  const Transforms transforms = skinning_transforms(rest, human_skeleton().joint_parents(), rotations);
  body.vertices = skin_vertices(body.vertices, body.skin->vertex_joints, body.skin->vertex_weights, transforms);
  const JointPositions joints = posed_joints(rest, transforms);
  for (int j = 0; j < human_skeleton().joint_count(); ++j) {
    Eigen::Matrix4f world = transforms[static_cast<std::size_t>(j)];
    world.topRightCorner<3, 1>() = joints.row(j).transpose();  // the joint's frame, turned with it
    body.skin->inverse_bind_matrices[static_cast<std::size_t>(j)] = world.inverse();
  }
  return body;
}

std::vector<Eigen::Matrix3f> raised_arm_bent_knee() {
  std::vector<Eigen::Matrix3f> rotations(static_cast<std::size_t>(human_skeleton().joint_count()), Eigen::Matrix3f::Identity());
  rotations[static_cast<std::size_t>(human_skeleton().index("left_shoulder"))] = Eigen::AngleAxisf(1.0f, Eigen::Vector3f::UnitZ()).toRotationMatrix();
  rotations[static_cast<std::size_t>(human_skeleton().index("right_elbow"))] = Eigen::AngleAxisf(-1.2f, Eigen::Vector3f::UnitY()).toRotationMatrix();
  rotations[static_cast<std::size_t>(human_skeleton().index("left_knee"))] = Eigen::AngleAxisf(0.8f, Eigen::Vector3f::UnitX()).toRotationMatrix();
  return rotations;
}

TEST(SkeletonRig, ASkinnedSourceAndReferenceAreRiggedByTheirSkeletons) {
  ForwardNetworks model = *test::tiny_forward_networks(1000, 3);
  const Mesh source = test::skinned_ellipsoid_body();
  const Mesh reference = posed_body(raised_arm_bent_knee());
  const PoseTransferResult result = transfer_pose(model, source, reference);
  EXPECT_TRUE(result.source_by_skeleton);
  EXPECT_TRUE(result.reference_by_skeleton);
  // The rigs are the files' own: their weights, and their joints where the skins put them.
  for (Eigen::Index v = 0; v < source.vertices.rows(); ++v) {
    ASSERT_EQ(result.source_rig.vertex_joints(v, 0), source.skin->vertex_joints(v, 0));
    ASSERT_FLOAT_EQ(result.source_rig.vertex_weights(v, 0), 1.0f);
  }
  EXPECT_LT((result.source_rig.joints - test::standing_skeleton()).cwiseAbs().maxCoeff(), 1e-4f);
  EXPECT_NE(describe_reading(result, PoseTransferOptions{}.fit).find("source rigged by its own skeleton, reference rigged by its own skeleton"),
            std::string::npos);
  // With both rigs true, the fit poses the source as the reference is posed, even with
  // untrained networks: the body comes back on its posed self (where the source stood: the
  // bounding boxes' centres, docs/design.md §2).
  EXPECT_TRUE(std::isfinite(result.fit_distance));
  const auto centred = [](const Vertices& v) { return Vertices(v.rowwise() - bounding_box(v).center().transpose()); };
  const double mean = (centred(result.posed.vertices) - centred(reference.vertices)).rowwise().norm().mean();
  EXPECT_LT(mean, 0.01) << "meters";
  PoseTransferOptions network;
  network.file_skeletons = false;
  const PoseTransferResult guessed = transfer_pose(model, source, reference, network);
  EXPECT_FALSE(guessed.source_by_skeleton);
  EXPECT_FALSE(guessed.reference_by_skeleton);
}

TEST(SkeletonRig, FollowsTheMeshIntoTheCanonicalFrameAndOntoAddedVertices) {
  Mesh body = test::skinned_ellipsoid_body();
  // The file in centimetres: the rig's joints come out in the canonical frame's meters.
  body.vertices *= 100.0f;
  for (Eigen::Matrix4f& inverse_bind : body.skin->inverse_bind_matrices) inverse_bind.topRightCorner<3, 1>() *= 100.0f;
  CanonicalFrame frame;
  frame.scale = 0.01f;
  frame.center = Eigen::Vector3f(0, 100.0f, 0);
  WeldedMesh welded = weld_vertices(body);
  std::optional<Rig> rig = welded_skeleton_rig(body, frame, welded);
  ASSERT_TRUE(rig);
  const JointPositions expected = (test::standing_skeleton().rowwise() - Eigen::RowVector3f(0, 1.0f, 0)).eval();
  EXPECT_LT((rig->joints - expected).cwiseAbs().maxCoeff(), 1e-4f);
  // A vertex added beside vertex 0 takes its weights.
  Vertices more(body.vertex_count() + 1, 3);
  more << to_canonical(frame, body.vertices), to_canonical(frame, body.vertices).row(0) + Eigen::RowVector3f(1e-3f, 0, 0);
  extend_to_added_vertices(*rig, more);
  ASSERT_EQ(rig->vertex_count(), body.vertex_count() + 1);
  EXPECT_EQ(rig->vertex_joints.row(body.vertex_count()), rig->vertex_joints.row(0));
  Mesh unskinned = body;
  unskinned.skin.reset();
  EXPECT_FALSE(welded_skeleton_rig(unskinned, frame, welded));
}

}  // namespace
}  // namespace skinpose
