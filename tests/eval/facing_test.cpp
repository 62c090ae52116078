// Bodies that face away (issue 11): the shipped model rigs a MakeHuman body turned round as
// the same body, and posing a source like a reference turned round gives the result turned
// round. Needs MakeHuman data (skips without it) and models/skinpose.pt.
#include <cmath>
#include <cstdio>

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include "skinpose/rig/skeleton.h"
#include "skinpose/data/pair_generator.h"
#include "skinpose/forward/forward_networks.h"
#include "skinpose/infer/pose_transfer.h"
#include "skinpose/infer/readings.h"
#include "skinpose/infer/rig_prediction.h"
#include "skinpose/mesh/geometry.h"
#include "support/makehuman_suite.h"

namespace skinpose {
namespace {

/// 180° about +Y, about the bounding box's centre.
Vertices turned_round(const Vertices& vertices) {
  const Eigen::RowVector3f centre = bounding_box(vertices).center().transpose();
  Vertices out = vertices.rowwise() - centre;
  out.col(0) *= -1;
  out.col(2) *= -1;
  return out.rowwise() + centre;
}

Mesh turned_round(Mesh mesh) {
  mesh.vertices = turned_round(mesh.vertices);
  return mesh;
}

class TurnedBodies : public ::testing::Test {
 protected:
  void SetUp() override {
    SKINPOSE_SKIP_WITHOUT_MAKEHUMAN();
    ASSERT_TRUE(std::filesystem::exists(SKINPOSE_DEFAULT_MODEL)) << "the shipped model is missing: " << SKINPOSE_DEFAULT_MODEL;
    networks_ = open_forward_networks(SKINPOSE_DEFAULT_MODEL);
    // Calm poses (every range scaled by 0.35), as a source near rest or a reference standing.
    // Wild sampler poses can fool the cues, and then the body is kept as read (facing.h).
    PairGeneratorOptions calm;
    calm.poses.calm_probability = 1.0;
    calm.library_probability = 0.0;
    generator_ = std::make_unique<PairGenerator>(std::shared_ptr<const BodyModel>(open_body_model("makehuman:" + test::makehuman_directory().string(), 1000)), calm);
  }
  TrainingPair pair(std::uint64_t index) const { return generator_->generate(/*seed=*/20261219, index); }  // never a training seed

  std::unique_ptr<ForwardNetworks> networks_;
  std::unique_ptr<PairGenerator> generator_;
};

/// Mean distance (m) between the joints of a rig and those of the rig of the same body turned round.
double joint_mismatch(const Rig& rig, const Rig& rig_of_turned, const Vertices& body) {
  const Eigen::RowVector3f centre = bounding_box(body).center().transpose();
  JointPositions back = rig_of_turned.joints.rowwise() - centre;
  back.col(0) *= -1;
  back.col(2) *= -1;
  back = back.rowwise() + centre;
  return (back - rig.joints).rowwise().norm().mean();
}

TEST_F(TurnedBodies, ABodyTurnedRoundIsRiggedAsTheSameBody) {
  FrameOptions meters;
  meters.meters_per_unit = 1.0f;
  meters.detect_facing = true;
  FrameOptions as_given = meters;
  as_given.detect_facing = false;
  for (std::uint64_t index = 0; index < 4; ++index) {
    const Mesh body = pair(index).source;
    const Rig rig = predict_rig(*networks_, body, "body", meters);
    const double mismatch = joint_mismatch(rig, predict_rig(*networks_, turned_round(body), "turned", meters), body.vertices);
    // Without facing detection: models before stretch 14 rigged the turned body mirrored
    // (joints swapped sides, > 5 cm); stretch 14, trained on bodies turned round, comes
    // within about 2 cm. Detection must never make it worse.
    const double undetected = joint_mismatch(rig, predict_rig(*networks_, turned_round(body), "turned", as_given), body.vertices);
    std::printf("body %d: joints %.1f mm from the turned body's (%.1f mm without facing detection)\n", static_cast<int>(index), 1000 * mismatch, 1000 * undetected);
    EXPECT_LT(mismatch, 0.01) << "body " << index;
    EXPECT_LE(mismatch, undetected + 1e-4) << "body " << index;
    EXPECT_GT(rig.joints(human_skeleton().index("left_hip"), 0), rig.joints(human_skeleton().index("right_hip"), 0));
  }
}

TEST_F(TurnedBodies, AReferenceTurnedRoundTurnsTheResult) {
  PoseTransferOptions options;
  options.source_frame.meters_per_unit = options.reference_frame.meters_per_unit = 1.0f;
  options.source_frame.detect_facing = options.reference_frame.detect_facing = true;
  for (std::uint64_t index = 0; index < 3; ++index) {
    const TrainingPair p = pair(index);
    const PoseTransferResult facing = transfer_pose(*networks_, p.source, p.reference, options);
    const PoseTransferResult away = transfer_pose(*networks_, p.source, turned_round(p.reference), options);
    EXPECT_FALSE(facing.reference_turned);
    EXPECT_TRUE(away.reference_turned) << "pair " << index;
    const Vertices expected = turned_round(facing.posed.vertices);
    const double height = p.source.vertices.col(1).maxCoeff() - p.source.vertices.col(1).minCoeff();
    const Eigen::RowVector3f offset = (bounding_box(away.posed.vertices).center() - bounding_box(expected).center()).transpose();
    const double rms = std::sqrt(((away.posed.vertices.rowwise() - offset) - expected).rowwise().squaredNorm().mean()) / height;
    std::printf("pair %d: the result for the turned reference is %.2f mm RMS per metre from the result turned\n", static_cast<int>(index), 1000 * rms);
    EXPECT_LT(rms, 0.005) << "pair " << index;
  }
}

/// The mesh turned by `degrees` about +Y, about its bounding box's centre.
Mesh turned_by(Mesh mesh, float degrees) {
  const Eigen::RowVector3f centre = bounding_box(mesh.vertices).center().transpose();
  const Eigen::Matrix3f turn = Eigen::AngleAxisf(degrees * static_cast<float>(EIGEN_PI) / 180.0f, Eigen::Vector3f::UnitY()).toRotationMatrix();
  mesh.vertices = ((mesh.vertices.rowwise() - centre) * turn.transpose()).rowwise() + centre;
  return mesh;
}

TEST_F(TurnedBodies, AReferenceFacingSidewaysIsReadFacingTheFrontWhereTheFitAsReadIsUnsettled) {
  // Shown a person facing sideways, the networks may misread it (they learnt ±45°); read
  // turned to face them, it is posed right (readings.h). These calm bodies the networks read
  // well enough as they are: the fit as read settles (under 4 cm) and no reading is tried;
  // asked to try them regardless, the reading that wins mostly faces the networks, and either
  // way the result is the truth's pose.
  PoseTransferOptions options;
  options.source_frame.meters_per_unit = options.reference_frame.meters_per_unit = 1.0f;
  PoseTransferOptions always = options;
  always.fit.settled_distance = 0.0f;
  int turned = 0;  // pairs whose reference is read turned to face the networks
  for (std::uint64_t index = 0; index < 3; ++index) {
    const TrainingPair p = pair(index);
    const Mesh reference = turned_by(p.reference, 90.0f);
    const Mesh target = turned_by(p.target, 90.0f);
    // The result is posed as the truth is, up to where the result sits (bounding-box centres).
    const auto error = [&](const Mesh& posed) {
      const Eigen::RowVector3f offset = (bounding_box(posed.vertices).center() - bounding_box(target.vertices).center()).transpose();
      return std::sqrt(((posed.vertices.rowwise() - offset) - target.vertices).rowwise().squaredNorm().mean());
    };
    const PoseTransferResult settled = transfer_pose(*networks_, p.source, reference, options);
    const PoseTransferResult read = transfer_pose(*networks_, p.source, reference, always);
    std::printf("pair %d: settled as read %.1f cm away, %.1f mm RMS from the truth; every reading tried: reference %s, %.1f mm\n", static_cast<int>(index),
                100 * settled.fit_distance, 1000 * error(settled.posed), describe_turn(read.reference_reading).c_str(), 1000 * error(read.posed));
    EXPECT_LT(settled.fit_distance, options.fit.settled_distance) << "pair " << index;
    EXPECT_TRUE(settled.reference_reading.isIdentity() && settled.source_reading.isIdentity()) << "pair " << index;
    turned += std::abs(turn_degrees(read.reference_reading)) > 45.0 ? 1 : 0;
    // A reading the wrong way round is a decimetre off; these are the truth's pose, within
    // what the networks reach for a body facing the front (about 3 cm on these pairs).
    EXPECT_LT(error(settled.posed), 0.05) << "pair " << index;
    EXPECT_LT(error(read.posed), 0.05) << "pair " << index;
  }
  // Calm bodies fit about as well either way, so the margin may keep one as read; most are
  // read facing the networks (2 of 3 on 22 Dec).
  EXPECT_GE(turned, 2);
}

}  // namespace
}  // namespace skinpose
