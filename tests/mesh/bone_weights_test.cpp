#include "skinpose/mesh/bone_weights.h"

#include <gtest/gtest.h>

#include "skinpose/mesh/isosurface.h"
#include "skinpose/util/error.h"

namespace skinpose {
namespace {

/// A capsule of radius 0.2 along x from −1 to 1 around two bones that meet at the origin.
struct TwoBoneCapsule {
  std::vector<Bone> bones = {{Eigen::Vector3f(-1, 0, 0), Eigen::Vector3f(0, 0, 0)}, {Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(1, 0, 0)}};
  Mesh mesh = isosurface([this](const Eigen::Vector3f& p) { return std::min(distance_to_bone(p, bones[0]), distance_to_bone(p, bones[1])) - 0.2f; },
                         Eigen::Vector3f(-1.3f, -0.3f, -0.3f), Eigen::Vector3f(1.3f, 0.3f, 0.3f), 0.04f);

  /// Bone 1's weight at each vertex [V].
  static Eigen::VectorXf second_bone(const BoneWeights& w) {
    Eigen::VectorXf out = Eigen::VectorXf::Zero(w.weights.rows());
    for (Eigen::Index v = 0; v < w.weights.rows(); ++v) {
      for (Eigen::Index k = 0; k < w.weights.cols(); ++k) out[v] += w.joints(v, k) == 1 ? w.weights(v, k) : 0.0f;
    }
    return out;
  }
};

void expect_blend_across_the_joint(const TwoBoneCapsule& capsule, const BoneWeights& weights) {
  const Eigen::VectorXf second = TwoBoneCapsule::second_bone(weights);
  for (Eigen::Index v = 0; v < weights.weights.rows(); ++v) {
    EXPECT_NEAR(weights.weights.row(v).sum(), 1.0f, 1e-5f);
    EXPECT_GE(weights.weights.row(v).minCoeff(), 0.0f);
    const float x = capsule.mesh.vertices(v, 0);
    if (x < -0.6f) EXPECT_LT(second[v], 0.05f) << x;  // far along bone 0: bone 0's
    if (x > 0.6f) EXPECT_GT(second[v], 0.95f) << x;
    if (std::abs(x) < 0.03f) EXPECT_NEAR(second[v], 0.5f, 0.2f) << x;  // at the joint: shared
  }
  // Bone 1's weight grows along x: a blend, not a cut.
  float mid_left = 0, mid_right = 0;
  int left = 0, right = 0;
  for (Eigen::Index v = 0; v < weights.weights.rows(); ++v) {
    const float x = capsule.mesh.vertices(v, 0);
    if (x > -0.15f && x < -0.05f) mid_left += second[v], ++left;
    if (x > 0.05f && x < 0.15f) mid_right += second[v], ++right;
  }
  ASSERT_GT(left, 0);
  ASSERT_GT(right, 0);
  EXPECT_LT(mid_left / left, 0.5f);
  EXPECT_GT(mid_right / right, 0.5f);
  EXPECT_GT(mid_left / left, 0.02f);
}

TEST(BoneWeights, HeatBlendsTwoBonesAcrossTheirJoint) {
  const TwoBoneCapsule capsule;
  expect_blend_across_the_joint(capsule, heat_bone_weights(capsule.mesh, capsule.bones));
}

TEST(BoneWeights, GeodesicFalloffBlendsTooButIsAnotherMethod) {
  const TwoBoneCapsule capsule;
  const BoneWeights heat = heat_bone_weights(capsule.mesh, capsule.bones);
  const BoneWeights geodesic = geodesic_bone_weights(capsule.mesh, capsule.bones);
  expect_blend_across_the_joint(capsule, geodesic);
  EXPECT_GT((TwoBoneCapsule::second_bone(heat) - TwoBoneCapsule::second_bone(geodesic)).cwiseAbs().maxCoeff(), 0.05f);
}

TEST(BoneWeights, EmptyInputIsRefused) {
  const TwoBoneCapsule capsule;
  EXPECT_THROW(heat_bone_weights(Mesh{}, capsule.bones), InvalidInputError);
  EXPECT_THROW(geodesic_bone_weights(capsule.mesh, {}), InvalidInputError);
  EXPECT_THROW(heat_bone_weights(capsule.mesh, capsule.bones, 0), InvalidInputError);
}

}  // namespace
}  // namespace skinpose
