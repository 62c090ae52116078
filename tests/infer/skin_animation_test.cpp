#include "skinpose/infer/skin_animation.h"

#include <cmath>

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include "skinpose/rig/lbs.h"
#include "skinpose/rig/skeleton.h"
#include "skinpose/io/gltf_animation.h"
#include "skinpose/io/gltf_io.h"
#include "skinpose/util/error.h"
#include "support/expect_error.h"
#include "support/test_meshes.h"

namespace skinpose {
namespace {

/// The ellipsoid body's rig: the human skeleton standing, each ellipsoid bound to one joint.
Rig ellipsoid_rig(const Mesh& body) {
  Rig rig;
  rig.joint_names = human_skeleton().joint_names();
  rig.joint_parents = human_skeleton().joint_parents();
  rig.joints = test::standing_skeleton();
  rig.vertex_joints = body.skin->vertex_joints;
  rig.vertex_weights = body.skin->vertex_weights;
  return rig;
}

/// Frame t of a small articulated motion: every joint swings by its own phase, the body walks.
Transforms swing(const Rig& rig, int t) {
  std::vector<Eigen::Matrix3f> local;
  for (int j = 0; j < rig.joint_count(); ++j) {
    const float angle = 0.4f * std::sin(0.7f * static_cast<float>(t) + 0.5f * static_cast<float>(j));
    local.push_back(Eigen::AngleAxisf(angle, Eigen::Vector3f(1.0f, 0.2f * static_cast<float>(j % 4), 0.3f).normalized()).toRotationMatrix());
  }
  return skinning_transforms(rig.joints, rig.joint_parents, local, Eigen::Vector3f(0.05f * static_cast<float>(t), 0.0f, 0.1f));
}

struct Motion {
  std::vector<Transforms> transforms;
  std::vector<Mesh> frames;
  std::vector<double> times;
};

Motion motion(const Mesh& body, const Rig& rig, int count) {
  Motion m;
  for (int t = 0; t < count; ++t) {
    m.transforms.push_back(swing(rig, t));
    Mesh frame = body;
    frame.skin.reset();
    frame.vertices = skin_vertices(body.vertices, rig.vertex_joints, rig.vertex_weights, m.transforms.back());
    m.frames.push_back(frame);
    m.times.push_back(0.5 * t);
  }
  return m;
}

float largest_gap(const Vertices& a, const Vertices& b) { return (a - b).rowwise().norm().maxCoeff(); }

/// The ellipsoid body unskinned, as a transfer's source is, and its rig.
class SkinAnimation : public ::testing::Test {
 protected:
  SkinAnimation() : body(test::skinned_ellipsoid_body()), rig(ellipsoid_rig(body)) { body.skin.reset(); }
  Mesh body;
  Rig rig;
};

TEST_F(SkinAnimation, AnArticulatedMotionPlaysBackExactlyThroughOurGltfReader) {
  test::ScratchDir dir;
  const Motion m = motion(body, rig, 5);
  const AnimatedRig animated = animated_rig(body, rig, m.transforms, m.frames, m.times, /*exact=*/false);
  EXPECT_LT(animated.max_error_mm_per_m, 1e-2);
  EXPECT_LE(animated.rms_error_mm_per_m, animated.max_error_mm_per_m);
  ASSERT_EQ(animated.animation.rotations.size(), 5u);
  EXPECT_TRUE(animated.animation.morph_offsets.empty());

  write_animated_gltf(dir.path("motion.glb"), animated.mesh, animated.animation);
  const Mesh bound = read_gltf(dir.path("motion.glb"));
  ASSERT_TRUE(bound.skin);
  EXPECT_EQ(bound.skin->joint_names, rig.joint_names);
  EXPECT_LT(largest_gap(bound.vertices, body.vertices), 1e-6f);  // bound at rest
  const AnimationFrames played = sample_gltf_animation(dir.path("motion.glb"), 2.0);  // keys are 0.5 s apart
  ASSERT_EQ(played.frames.size(), 5u);
  for (std::size_t t = 0; t < 5; ++t) {
    EXPECT_DOUBLE_EQ(played.times[t], m.times[t]);
    EXPECT_LT(largest_gap(played.frames[t].vertices, m.frames[t].vertices), 1e-4f) << "frame " << t;
  }
}

TEST_F(SkinAnimation, JointsPulledApartAreMeasuredAndExactKeysAddThemBackAsMorphTargets) {
  test::ScratchDir dir;
  Motion m = motion(body, rig, 3);
  // The left forearm's transform slides 4 cm off its elbow in the middle frame: no joint tree
  // can play that, so plain skinning misses it by about that much.
  const int elbow = 18;
  m.transforms[1][elbow](1, 3) += 0.04f;
  m.frames[1].vertices = skin_vertices(body.vertices, rig.vertex_joints, rig.vertex_weights, m.transforms[1]);
  const float height = (body.vertices.colwise().maxCoeff() - body.vertices.colwise().minCoeff()).maxCoeff();

  const AnimatedRig plain = animated_rig(body, rig, m.transforms, m.frames, m.times, /*exact=*/false);
  double measured = 0;
  for (std::size_t t = 0; t < 3; ++t) {
    measured = std::max(measured, 1000.0 * largest_gap(play_skin_animation(rig, body.vertices, plain.animation, t), m.frames[t].vertices) / height);
  }
  EXPECT_NEAR(plain.max_error_mm_per_m, measured, 1e-3);
  EXPECT_GT(plain.max_error_mm_per_m, 5.0);
  EXPECT_LT(plain.max_error_mm_per_m, 1000.0 * 0.041 / height);
  EXPECT_EQ(plain.animation.extras["plain_skinning_error_mm_per_m"]["max"].get<double>(), plain.max_error_mm_per_m);

  const AnimatedRig exact = animated_rig(body, rig, m.transforms, m.frames, m.times, /*exact=*/true);
  ASSERT_EQ(exact.animation.morph_offsets.size(), 3u);
  for (std::size_t t = 0; t < 3; ++t) {
    // A morph target moves the bind pose, before skinning.
    const Vertices morphed = body.vertices + exact.animation.morph_offsets[t];
    EXPECT_LT(largest_gap(play_skin_animation(rig, morphed, exact.animation, t), m.frames[t].vertices), 1e-4f) << "frame " << t;
  }
  write_animated_gltf(dir.path("exact.glb"), exact.mesh, exact.animation);
  tinygltf::Model model;
  std::string error, warning;
  ASSERT_TRUE(tinygltf::TinyGLTF().LoadBinaryFromFile(&model, &error, &warning, dir.path("exact.glb").string())) << error;
  ASSERT_EQ(model.meshes.size(), 1u);
  EXPECT_EQ(model.meshes[0].primitives[0].targets.size(), 3u);
  ASSERT_EQ(model.animations.size(), 1u);
  int weight_channels = 0, rotation_channels = 0, translation_channels = 0;
  for (const tinygltf::AnimationChannel& channel : model.animations[0].channels) {
    weight_channels += channel.target_path == "weights";
    rotation_channels += channel.target_path == "rotation";
    translation_channels += channel.target_path == "translation";
  }
  EXPECT_EQ(weight_channels, 1);
  EXPECT_EQ(rotation_channels, 24);
  EXPECT_EQ(translation_channels, 1);  // the root's only: the others keep their bones' lengths
}

TEST_F(SkinAnimation, AnAnimationThatDoesNotFitTheSkinIsAnErrorNamingTheFile) {
  test::ScratchDir dir;
  const Motion m = motion(body, rig, 2);
  AnimatedRig animated = animated_rig(body, rig, m.transforms, m.frames, m.times, false);
  Mesh unskinned = animated.mesh;
  unskinned.skin.reset();
  const std::string path = dir.path("bad.glb").string();
  EXPECT_EQ(test::error_message<InvalidInputError>([&] { write_animated_gltf(path, unskinned, animated.animation); }),
            path + ": an animated glTF needs a skinned mesh");
  animated.animation.times = {1.0, 0.5};
  EXPECT_NE(test::error_message<InvalidInputError>([&] { write_animated_gltf(path, animated.mesh, animated.animation); }).find("does not increase"),
            std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_THROW(animated_rig(body, rig, m.transforms, {m.frames[0]}, m.times, false), InvalidInputError);
}

}  // namespace
}  // namespace skinpose
