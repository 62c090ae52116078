#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/LU>
#include <gtest/gtest.h>

#include "skinpose/mesh/canonical_frame.h"
#include "skinpose/mesh/orientation.h"
#include "support/test_meshes.h"

namespace skinpose {
namespace {

constexpr std::array kAxes = {Axis::positive_x, Axis::negative_x, Axis::positive_y, Axis::negative_y, Axis::positive_z, Axis::negative_z};

/// The 24 ways a file can stand: (up, front) with front ⟂ up.
std::vector<std::pair<Axis, Axis>> every_axis_convention() {
  std::vector<std::pair<Axis, Axis>> out;
  for (const Axis up : kAxes) {
    for (const Axis front : kAxes) {
      if (std::abs(axis_vector(up).dot(axis_vector(front))) < 0.5f) out.emplace_back(up, front);
    }
  }
  return out;
}

/// The mesh (+Y up, facing +Z) turned so that it stands along `up` and faces `front`; a skin's
/// bind follows.
Mesh stand(Mesh mesh, Axis up, Axis front) {
  const Eigen::Matrix3f turn = rotation_to_canonical(up, front).transpose();  // canonical → file
  mesh.vertices = mesh.vertices * turn.transpose();
  if (mesh.skin) {
    for (Eigen::Matrix4f& inverse_bind : mesh.skin->inverse_bind_matrices) {
      Eigen::Matrix4f bind = inverse_bind.inverse();
      bind.block<3, 3>(0, 0) = turn * bind.block<3, 3>(0, 0);
      bind.block<3, 1>(0, 3) = turn * bind.block<3, 1>(0, 3);
      inverse_bind = bind.inverse();
    }
  }
  return mesh;
}

std::string describe(Axis up, Axis front) { return "up " + axis_name(up) + ", front " + axis_name(front); }

TEST(Orientation, ShapeFindsEveryAxisConventionOfAStandingBodyButATurnedOverY) {
  for (const auto& [up, front] : every_axis_convention()) {
    const Orientation found = orientation_from_shape(stand(test::ellipsoid_body(), up, front));
    // A posed +Y body can look upside down, so the shape never turns +Y over (−Y needs --up).
    if (up == Axis::negative_y) {
      EXPECT_EQ(found.up, Axis::positive_y);
      continue;
    }
    EXPECT_EQ(describe(found.up, found.front), describe(up, front)) << found.evidence;
  }
}

TEST(Orientation, EachFootAgainstItsOwnShinReadsAStrideEitherWay) {
  Mesh stride = test::ellipsoid_body();
  // The left leg a step forwards, the right one back: the shins stand at different depths.
  for (Eigen::Index v = 0; v < stride.vertices.rows(); ++v) {
    if (stride.vertices(v, 1) < 0.9f && std::abs(stride.vertices(v, 0)) > 0.03f) stride.vertices(v, 2) += stride.vertices(v, 0) > 0 ? 0.25f : -0.25f;
  }
  for (const Axis front : {Axis::positive_z, Axis::negative_z}) {
    const Orientation found = orientation_from_shape(stand(stride, Axis::positive_y, front));
    EXPECT_EQ(describe(found.up, found.front), describe(Axis::positive_y, front)) << found.evidence;
  }
}

TEST(Orientation, FeetLongerThanFeetSayNothing) {
  Mesh body = test::ellipsoid_body();
  // The feet stretched along the depth axis to a third of the height (skis; a shin along the floor).
  for (Eigen::Index v = 0; v < body.vertices.rows(); ++v) {
    if (body.vertices(v, 1) < 0.1f) body.vertices(v, 2) *= 4.0f;
  }
  const Orientation found = orientation_from_shape(stand(body, Axis::positive_y, Axis::negative_z));
  EXPECT_EQ(found.front, Axis::positive_z) << found.evidence;
  EXPECT_NE(found.evidence.find("default"), std::string::npos) << found.evidence;
}

TEST(Orientation, HandsOverheadDoNotTurnAYUpBodyOver) {
  Mesh body = test::ellipsoid_body();
  // Everything above the shoulders' height beside the head (the arms) raised: mirror the arms up.
  for (Eigen::Index v = 0; v < body.vertices.rows(); ++v) {
    if (std::abs(body.vertices(v, 0)) > 0.2f && body.vertices(v, 1) < 1.45f) {
      const float out = std::abs(body.vertices(v, 0)) - 0.2f;
      body.vertices(v, 1) = 1.45f + (1.45f - body.vertices(v, 1)) + out;
    }
  }
  EXPECT_GT(body.vertices.col(1).maxCoeff(), 1.95f);  // the hands are the top now
  EXPECT_EQ(orientation_from_shape(body).up, Axis::positive_y);
}

TEST(Orientation, ShapeWithoutToesKeepsTheDefaultFrontOnTheNarrowAxis) {
  Mesh body = test::ellipsoid_body();
  // Feet cut back to under the ankles: nothing tells front from back.
  for (Eigen::Index v = 0; v < body.vertices.rows(); ++v) {
    if (body.vertices(v, 1) < 0.12f) body.vertices(v, 2) = std::clamp(body.vertices(v, 2), -0.05f, 0.05f);
  }
  const Orientation found = orientation_from_shape(body);
  EXPECT_EQ(describe(found.up, found.front), describe(Axis::positive_y, Axis::positive_z));
  EXPECT_NE(found.evidence.find("default"), std::string::npos) << found.evidence;
}

/// skeleton.h's names rewritten the way other tools name the same joints.
std::map<std::string, std::string> names_in(const std::string& convention) {
  if (convention == "mixamo") {
    return {{"head", "mixamorig:Head"}, {"left_ankle", "mixamorig:LeftFoot"}, {"right_ankle", "mixamorig:RightFoot"},
            {"left_foot", "mixamorig:LeftToeBase"}, {"right_foot", "mixamorig:RightToeBase"}, {"left_wrist", "mixamorig:LeftHand"},
            {"right_wrist", "mixamorig:RightHand"}, {"left_hand", "mixamorig:LeftHandIndex1"}, {"right_hand", "mixamorig:RightHandIndex1"}};
  }
  if (convention == "blender") {
    return {{"head", "head"}, {"left_ankle", "foot.L"}, {"right_ankle", "foot.R"}, {"left_foot", "toe.L"}, {"right_foot", "toe.R"},
            {"left_wrist", "hand.L"}, {"right_wrist", "hand.R"}};
  }
  if (convention == "biped") {
    return {{"head", "Bip01 Head"}, {"left_ankle", "Bip01 L Foot"}, {"right_ankle", "Bip01 R Foot"}, {"left_foot", "Bip01 L Toe0"},
            {"right_foot", "Bip01 R Toe0"}, {"left_wrist", "Bip01 L Hand"}, {"right_wrist", "Bip01 R Hand"}};
  }
  if (convention == "daz") return {{"head", "head"}, {"left_ankle", "lFoot"}, {"right_ankle", "rFoot"}, {"left_wrist", "lHand"}, {"right_wrist", "rHand"}};
  return {};  // skeleton.h's own: left_ankle, right_hand, head, …
}

TEST(Orientation, SkeletonFindsEveryAxisConventionWhateverToolNamedTheJoints) {
  for (const std::string convention : {"skinpose", "mixamo", "blender", "biped", "daz"}) {
    Mesh body = test::skinned_ellipsoid_body();
    const std::map<std::string, std::string> renamed = names_in(convention);
    for (std::size_t j = 0; j < body.skin->joint_names.size() && convention != "skinpose"; ++j) {
      const auto found = renamed.find(body.skin->joint_names[j]);
      body.skin->joint_names[j] = found != renamed.end() ? found->second : "bone" + std::to_string(j);  // others say nothing
    }
    for (const auto& [up, front] : every_axis_convention()) {
      const std::optional<Orientation> found = orientation_from_skeleton(stand(body, up, front).skin.value());
      ASSERT_TRUE(found.has_value()) << convention;
      EXPECT_EQ(describe(found->up, found->front), describe(up, front)) << convention;
    }
  }
}

TEST(Orientation, SkeletonWithoutTellingNamesSaysNothing) {
  EXPECT_FALSE(orientation_from_skeleton(test::chain_skin(10, 5)).has_value());
}

TEST(Orientation, SkeletonBeatsTheFormatWhichBeatsTheShape) {
  // Z-up data in a glTF that breaks glTF's convention: the skeleton knows.
  Mesh body = stand(test::skinned_ellipsoid_body(), Axis::positive_z, Axis::negative_y);
  body.format_y_up_z_front = true;
  Orientation found = detect_orientation(body);
  EXPECT_EQ(found.source, Orientation::Source::skeleton);
  EXPECT_EQ(describe(found.up, found.front), describe(Axis::positive_z, Axis::negative_y));
  body.skin.reset();
  found = detect_orientation(body);
  EXPECT_EQ(found.source, Orientation::Source::format);
  EXPECT_EQ(describe(found.up, found.front), describe(Axis::positive_y, Axis::positive_z));
  body.format_y_up_z_front = false;
  found = detect_orientation(body);
  EXPECT_EQ(found.source, Orientation::Source::shape);
  EXPECT_EQ(describe(found.up, found.front), describe(Axis::positive_z, Axis::negative_y));
}

TEST(Orientation, AReferenceOnlyItsShapeOrientsTakesTheSourceAxes) {
  FrameOptions reference;
  reference.detect_axes = true;
  reference.axes_when_shape_only = Orientation{Axis::negative_x, Axis::positive_y, Orientation::Source::shape, "as the source"};
  const Mesh lying = stand(test::ellipsoid_body(), Axis::positive_z, Axis::negative_y);
  Orientation found = resolve_orientation(lying, reference);
  EXPECT_EQ(describe(found.up, found.front), describe(Axis::negative_x, Axis::positive_y));
  // A skeleton speaks for itself.
  found = resolve_orientation(stand(test::skinned_ellipsoid_body(), Axis::positive_z, Axis::negative_y), reference);
  EXPECT_EQ(describe(found.up, found.front), describe(Axis::positive_z, Axis::negative_y));
  // Flags win over everything.
  FrameOptions given;
  given.up = Axis::positive_y;
  EXPECT_EQ(resolve_orientation(lying, given).up, Axis::positive_y);
  given.detect_axes = true;
  given.front = Axis::positive_x;
  found = resolve_orientation(lying, given);
  EXPECT_EQ(describe(found.up, found.front), describe(Axis::positive_z, Axis::positive_x));
}

TEST(Orientation, DefaultFrontIsWhatTheShortestTurnToYUpMakesFront) {
  for (const Axis up : kAxes) {
    EXPECT_TRUE(rotation_to_canonical(up, default_front(up)).isApprox(rotation_to_y_up(up))) << axis_name(up);
  }
}

TEST(Orientation, CanonicalFrameOfADetectedBodyIsUpright) {
  FrameOptions detect;
  detect.detect_axes = true;
  const Mesh upright = test::skinned_ellipsoid_body();
  for (const auto& [up, front] : every_axis_convention()) {
    const Mesh turned = stand(upright, up, front);
    const CanonicalFrame frame = canonical_frame(turned, detect, "body");
    const Vertices canonical = to_canonical(frame, turned.vertices);
    const Vertices expected = to_canonical(canonical_frame(upright, FrameOptions{}, "body"), upright.vertices);
    EXPECT_LT((canonical - expected).cwiseAbs().maxCoeff(), 1e-4f) << describe(up, front);
  }
}

}  // namespace
}  // namespace skinpose
