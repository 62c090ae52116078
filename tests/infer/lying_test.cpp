#include "skinpose/infer/lying.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "skinpose/body/quadruped_skeleton.h"
#include "skinpose/infer/pose_transfer.h"
#include "skinpose/mesh/geometry.h"
#include "support/test_meshes.h"

namespace skinpose {
namespace {

/// A four-legged body's trunk, standing: long along Z (fuller at the front, +Z), taller
/// than wide, so that lying on its side it is another shape. Meters.
Mesh standing_trunk() {
  Mesh mesh = test::icosphere(3);  // 642 vertices: at the test networks' resolution, kept whole
  for (Eigen::Index v = 0; v < mesh.vertices.rows(); ++v) {
    const float z = mesh.vertices(v, 2), fuller = 1.0f + 0.3f * z;
    mesh.vertices.row(v) = Eigen::RowVector3f(0.2f * fuller * mesh.vertices(v, 0), 0.35f * fuller * mesh.vertices(v, 1), 0.9f * z);
  }
  return mesh;
}

Eigen::Matrix3f onto_its_side() { return Eigen::AngleAxisf(static_cast<float>(EIGEN_PI / 2), Eigen::Vector3f::UnitZ()).toRotationMatrix(); }

FeatureMatrix centred(const Vertices& vertices) {
  const BoundingBox box = bounding_box(vertices);
  return vertices.rowwise() - box.center().transpose();
}

/// What the networks do with a body on its side: they rig a standing one right and any
/// other wrongly (here the trunk's front and back halves, scattered over the surface); and
/// they pose the source as it stands, which is right for a standing reference.
class UprightOnlyNetworks : public PoseNetworks {
 public:
  explicit UprightOnlyNetworks(const Mesh& standing) : standing_(centred(standing.vertices)) {
    config_ = NetworkConfig::standard(quadruped_skeleton());
    config_.network_vertices = 1000;
    joints_ = JointPositions::Zero(config_.skeleton.joint_count(), 3);
    for (int j = 0; j < config_.skeleton.joint_count(); ++j) joints_.row(j) << 0.0f, 0.0f, -0.6f + 0.05f * static_cast<float>(j);
    front_ = config_.skeleton.index("spine1");
  }
  const NetworkConfig& config() const override { return config_; }

  std::vector<NetworkRig> rig(const std::vector<const NetworkInput*>& meshes) override {
    std::vector<NetworkRig> rigs;
    for (const NetworkInput* mesh : meshes) {
      const bool stands = mesh->vertices.rows() == standing_.rows() && (mesh->vertices - standing_).rowwise().norm().maxCoeff() < 0.01f;
      NetworkRig rig{FeatureMatrix::Zero(mesh->vertices.rows(), config_.skeleton.joint_count()), joints_};
      for (Eigen::Index v = 0; v < mesh->vertices.rows(); ++v) {
        const bool front = stands ? standing_(v, 2) > 0.0f : v % 2 == 0;
        rig.weights(v, front ? front_ : 0) = 1.0f;
      }
      rigs.push_back(std::move(rig));
    }
    return rigs;
  }
  std::vector<Vertices> transfer(const NetworkInput& source, const NetworkRig&, const std::vector<const NetworkInput*>& references,
                                 const std::vector<NetworkRig>&) override {
    return std::vector<Vertices>(references.size(), source.vertices);
  }

 private:
  NetworkConfig config_;
  FeatureMatrix standing_;
  JointPositions joints_;
  int front_ = 0;
};

PoseTransferOptions in_meters() {
  PoseTransferOptions options;
  options.source_frame.meters_per_unit = options.reference_frame.meters_per_unit = 1.0f;
  return options;
}

double rms_between(const Vertices& a, const Vertices& b) {
  return std::sqrt((centred(a) - centred(b)).rowwise().squaredNorm().mean());
}

TEST(Lying, FourLeggedBodiesAreRolledAQuarterTurnEachWayAboutTheirLength) {
  const std::vector<Eigen::Matrix3f> rolls = upright_rolls(BodyPlan::quadruped);
  ASSERT_EQ(rolls.size(), 2u);
  for (const Eigen::Matrix3f& roll : rolls) {
    const Eigen::AngleAxisf turn(roll);
    EXPECT_NEAR(turn.angle(), EIGEN_PI / 2, 1e-5);
    EXPECT_GT(std::abs(turn.axis().z()), 1.0f - 1e-5f);
  }
  EXPECT_TRUE((rolls[0] * rolls[1]).isIdentity(1e-6f));
  // One of them stands a body on its side up again.
  const Eigen::Matrix3f up = onto_its_side().transpose();
  EXPECT_TRUE(rolls[0].isApprox(up, 1e-6f) || rolls[1].isApprox(up, 1e-6f));
  EXPECT_TRUE(upright_rolls(BodyPlan::biped).empty());
}

TEST(Lying, AReferenceOnItsSideIsRiggedStoodUpAndTheResultLiesLikeIt) {
  const Mesh source = standing_trunk();
  Mesh reference = source;
  reference.vertices = source.vertices * onto_its_side().transpose();
  UprightOnlyNetworks networks(source);

  PoseTransferOptions options = in_meters();
  const PoseTransferResult rolled = transfer_pose(networks, source, reference, options);
  EXPECT_LT(rms_between(rolled.posed.vertices, reference.vertices), 0.01);
  // The reference's rig is the standing copy's, turned back onto its side: front half forward.
  const int front = networks.config().skeleton.index("spine1");
  for (Eigen::Index v = 0; v < reference.vertices.rows(); v += 7) {
    if (std::abs(reference.vertices(v, 2)) < 0.1f) continue;
    Eigen::Index strongest = 0;
    rolled.reference_rig.vertex_weights.row(v).maxCoeff(&strongest);
    EXPECT_EQ(rolled.reference_rig.vertex_joints(v, strongest) == front, reference.vertices(v, 2) > 0.0f) << v;
  }

  // Without the rolls the lying reference's rig is wrong, no fit explains it, and the source
  // stays standing.
  options.fit.also_rolled = false;
  const PoseTransferResult as_read = transfer_pose(networks, source, reference, options);
  EXPECT_GT(rms_between(as_read.posed.vertices, reference.vertices), 0.05);
  EXPECT_LT(rms_between(as_read.posed.vertices, source.vertices), 1e-4);
}

TEST(Lying, ASourceOnItsSideIsRiggedStoodUpAndPosedLikeAStandingReference) {
  const Mesh standing = standing_trunk();
  Mesh lying = standing;
  lying.vertices = standing.vertices * onto_its_side().transpose();
  UprightOnlyNetworks networks(standing);
  PoseTransferOptions options = in_meters();
  const PoseTransferResult result = transfer_pose(networks, lying, standing, options);
  EXPECT_EQ(result.posed.triangles, lying.triangles);
  EXPECT_LT(rms_between(result.posed.vertices, standing.vertices), 0.01);
  options.fit.also_rolled = false;
  EXPECT_GT(rms_between(transfer_pose(networks, lying, standing, options).posed.vertices, standing.vertices), 0.05);
}

TEST(Lying, AStandingReferenceKeepsItsOwnRig) {
  const Mesh source = standing_trunk();
  UprightOnlyNetworks networks(source);
  const PoseTransferResult result = transfer_pose(networks, source, source, in_meters());
  EXPECT_LT(rms_between(result.posed.vertices, source.vertices), 1e-3);
  EXPECT_TRUE(result.reference_rig.joints.isApprox(result.source_rig.joints, 1e-4f));
}

}  // namespace
}  // namespace skinpose
