#include "skinpose/infer/facing.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "skinpose/rig/skeleton.h"

namespace skinpose {
namespace {

/// A stick body facing +Z, in meters: knees a little ahead of the hip-ankle line, elbows a
/// little behind the shoulder-wrist line, toes ahead of the ankles.
JointPositions front_facing_joints() {
  JointPositions j(human_skeleton().joint_count(), 3);
  auto set = [&](const char* name, float x, float y, float z) { j.row(human_skeleton().index(name)) << x, y, z; };
  auto pair = [&](const char* side_joint, float x, float y, float z) {
    set((std::string("left_") + side_joint).c_str(), x, y, z);
    set((std::string("right_") + side_joint).c_str(), -x, y, z);
  };
  set("pelvis", 0, 0.95f, 0), set("spine1", 0, 1.05f, -0.02f), set("spine2", 0, 1.2f, -0.03f), set("spine3", 0, 1.35f, -0.03f);
  set("neck", 0, 1.5f, -0.02f), set("head", 0, 1.62f, 0.02f);
  pair("hip", 0.09f, 0.9f, 0), pair("knee", 0.09f, 0.5f, 0.03f), pair("ankle", 0.09f, 0.08f, -0.01f), pair("foot", 0.09f, 0.02f, 0.12f);
  pair("collar", 0.07f, 1.42f, -0.02f), pair("shoulder", 0.18f, 1.42f, -0.03f), pair("elbow", 0.2f, 1.15f, -0.06f);
  pair("wrist", 0.22f, 0.9f, 0), pair("hand", 0.22f, 0.82f, 0.01f);
  return j;
}

/// Points along every bone, each owned by the bone's child joint.
struct StickBody {
  FeatureMatrix points;
  std::vector<int> owner;
};

StickBody stick_body(const JointPositions& joints) {
  const auto& parents = human_skeleton().joint_parents();
  constexpr int kPerBone = 8;
  StickBody body;
  body.points.resize((human_skeleton().joint_count() - 1) * kPerBone, 3);
  int row = 0;
  for (int j = 1; j < human_skeleton().joint_count(); ++j) {
    for (int k = 1; k <= kPerBone; ++k) {
      const float t = static_cast<float>(k) / kPerBone;
      body.points.row(row++) = (1 - t) * joints.row(parents[static_cast<std::size_t>(j)]) + t * joints.row(j);
      body.owner.push_back(j);
    }
  }
  return body;
}

Eigen::Matrix3f turn() { return Eigen::Vector3f(-1, 1, -1).asDiagonal(); }

NetworkRig one_hot_rig(const JointPositions& joints, const std::vector<int>& owner) {
  NetworkRig rig{FeatureMatrix::Zero(static_cast<Eigen::Index>(owner.size()), human_skeleton().joint_count()), joints};
  for (std::size_t v = 0; v < owner.size(); ++v) rig.weights(static_cast<Eigen::Index>(v), owner[v]) = 1.0f;
  return rig;
}

/// What the rigging net does: it rigs a front-facing body right, and one facing away as a
/// front-facing body, mirrored (the joints at +X are called left; the toes point backwards).
class MirroringRigger : public PoseNetworks {
 public:
  MirroringRigger() : config_(NetworkConfig::standard()), joints_(front_facing_joints()), body_(stick_body(joints_)) {}
  const NetworkConfig& config() const override { return config_; }
  std::vector<NetworkRig> rig(const std::vector<const NetworkInput*>& meshes) override {
    ++batches;
    std::vector<NetworkRig> rigs;
    for (const NetworkInput* mesh : meshes) {
      const FeatureMatrix turned = body_.points * turn();
      if ((mesh->vertices - body_.points).norm() < (mesh->vertices - turned).norm()) {
        rigs.push_back(one_hot_rig(joints_, body_.owner));
        continue;
      }
      JointPositions believed(human_skeleton().joint_count(), 3);
      for (int j = 0; j < human_skeleton().joint_count(); ++j) believed.row(j) = joints_.row(human_skeleton().mirrored(j)) * turn();
      std::vector<int> owner;
      for (int j : body_.owner) owner.push_back(human_skeleton().mirrored(j));
      rigs.push_back(one_hot_rig(believed, owner));
    }
    return rigs;
  }
  std::vector<Vertices> transfer(const NetworkInput&, const NetworkRig&, const std::vector<const NetworkInput*>&, const std::vector<NetworkRig>&) override {
    return {};
  }

  const JointPositions& joints() const { return joints_; }
  const StickBody& body() const { return body_; }
  int batches = 0;

 private:
  NetworkConfig config_;
  JointPositions joints_;
  StickBody body_;
};

/// The stick body as a prepared mesh (network frame = canonical frame, centre at 0).
PreparedMesh prepared(const FeatureMatrix& points) {
  PreparedMesh mesh;
  mesh.network.input.vertices = points;
  mesh.network.simplified.mesh.vertices = points;
  mesh.network.centre.setZero();
  mesh.welded.mesh.vertices = points;
  return mesh;
}

TEST(Facing, TheCuesTellAFrontFacingRigFromAMirroredOne) {
  MirroringRigger rigger;
  const StickBody& body = rigger.body();
  NetworkInput front, away;
  front.vertices = body.points;
  away.vertices = body.points * turn();
  const std::vector<NetworkRig> rigs = rigger.rig({&front, &away});
  const auto& names = rigger.config().skeleton.joint_names();
  const FacingCues as_read = facing_cues(front, rigs[0], names), mirrored = facing_cues(away, rigs[1], names);
  ASSERT_TRUE(as_read.found && mirrored.found);
  for (int side = 0; side < 2; ++side) {
    EXPECT_GT(as_read.legs[side], 0.0) << side;
    EXPECT_GT(as_read.arms[side], 0.0) << side;
    EXPECT_LT(mirrored.legs[side], 0.0) << side;
    EXPECT_LT(mirrored.arms[side], 0.0) << side;
  }
  EXPECT_FALSE(faces_away(as_read, mirrored));  // a front-facing body stays
  EXPECT_TRUE(faces_away(mirrored, as_read));   // one facing away is turned
  // A skeleton without the joints the cues need gives no evidence either way.
  EXPECT_FALSE(facing_cues(front, rigs[0], std::vector<std::string>(human_skeleton().joint_count(), "bone")).found);
  EXPECT_FALSE(faces_away(FacingCues{}, as_read));
}

TEST(Facing, OneLegIsNotEnough) {
  FacingCues as_read, turned;
  as_read.found = turned.found = true;
  // Strong evidence from one leg and the arms, while the other leg says the body faces front.
  as_read.legs[0] = -20, as_read.legs[1] = 2, turned.legs[0] = 0, turned.legs[1] = 0;
  EXPECT_FALSE(faces_away(as_read, turned));
  as_read.legs[1] = -1;
  EXPECT_TRUE(faces_away(as_read, turned));
}

TEST(Facing, ABodyFacingAwayIsTurnedAndGetsTheRigOfItsTurn) {
  MirroringRigger rigger;
  PreparedMesh away = prepared(rigger.body().points * turn());
  const Eigen::Matrix3f rotation_before = away.frame.rotation;
  const std::vector<NetworkRig> rigs = rig_facing_forward(rigger, {&away}, /*detect_facing=*/true);
  EXPECT_EQ(rigger.batches, 1);  // both turns in one batch
  ASSERT_EQ(rigs.size(), 1u);
  EXPECT_TRUE(away.turned);
  EXPECT_TRUE(away.frame.rotation.isApprox(turn() * rotation_before));
  EXPECT_TRUE(away.network.input.vertices.isApprox(rigger.body().points));
  EXPECT_TRUE(away.welded.mesh.vertices.isApprox(rigger.body().points));
  EXPECT_TRUE(rigs[0].joints.isApprox(rigger.joints()));
  // The left hip is the body's own left: at +X once turned to face +Z.
  EXPECT_GT(rigs[0].joints(human_skeleton().index("left_hip"), 0), 0.0f);
}

TEST(Facing, AFrontFacingBodyStaysAndDetectionCanBeOff) {
  MirroringRigger rigger;
  PreparedMesh front = prepared(rigger.body().points);
  EXPECT_TRUE(rig_facing_forward(rigger, {&front}, true)[0].joints.isApprox(rigger.joints()));
  EXPECT_FALSE(front.turned);
  PreparedMesh away = prepared(rigger.body().points * turn());
  rig_facing_forward(rigger, {&away}, /*detect_facing=*/false);
  EXPECT_FALSE(away.turned);
}

TEST(Facing, TurningAroundTwiceChangesNothing) {
  MirroringRigger rigger;
  PreparedMesh mesh = prepared(rigger.body().points);
  mesh.network.centre << 0.1f, 0.9f, -0.2f;
  mesh.frame.rotation = Eigen::AngleAxisf(0.3f, Eigen::Vector3f::UnitX()).toRotationMatrix();
  const PreparedMesh before = mesh;
  turn_around(mesh);
  EXPECT_TRUE(mesh.turned);
  EXPECT_FALSE(mesh.network.centre.isApprox(before.network.centre));
  turn_around(mesh);
  EXPECT_FALSE(mesh.turned);
  EXPECT_TRUE(mesh.frame.rotation.isApprox(before.frame.rotation));
  EXPECT_TRUE(mesh.network.centre.isApprox(before.network.centre));
  EXPECT_TRUE(mesh.network.input.vertices.isApprox(before.network.input.vertices));
}

}  // namespace
}  // namespace skinpose
