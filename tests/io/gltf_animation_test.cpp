#include "skinpose/io/gltf_animation.h"

#include <cmath>
#include <cstring>

#include <Eigen/LU>
#include <gtest/gtest.h>

#include "skinpose/io/gltf_io.h"
#include "skinpose/util/error.h"
#include "support/expect_error.h"
#include "support/hand_written_gltf.h"
#include "support/test_meshes.h"

namespace skinpose {
namespace {

void expect_vertex(const Mesh& mesh, int v, double x, double y, double z) {
  EXPECT_NEAR(mesh.vertices(v, 0), x, 1e-5) << "vertex " << v;
  EXPECT_NEAR(mesh.vertices(v, 1), y, 1e-5) << "vertex " << v;
  EXPECT_NEAR(mesh.vertices(v, 2), z, 1e-5) << "vertex " << v;
}

TEST(GltfAnimation, SkinnedVerticesFollowLinearAndCubicChannels) {
  test::ScratchDir dir;
  const auto path = dir.write("arm.gltf", test::HandWrittenSkin().json(/*animated=*/true));
  const AnimationFrames bend = sample_gltf_animation(path, 4.0);
  EXPECT_EQ(bend.name, "bend");
  ASSERT_EQ(bend.frames.size(), 5u);  // 0, 0.25, …, 1 s
  EXPECT_DOUBLE_EQ(bend.times[2], 0.5);
  const Mesh rest = read_gltf(path);
  for (const Mesh& frame : bend.frames) {
    EXPECT_EQ(frame.triangles, rest.triangles);
    ASSERT_TRUE(frame.skin.has_value());  // bound to the frame's pose, as read_gltf binds it
    EXPECT_EQ(frame.skin->vertex_joints, rest.skin->vertex_joints);
  }
  for (int v = 0; v < 4; ++v) expect_vertex(bend.frames[0], v, rest.vertices(v, 0), rest.vertices(v, 1), rest.vertices(v, 2));
  // At 0.5 s: the elbow has turned 45° (slerp halfway); the root has risen 2 (Hermite with
  // zero tangents is 0.5 at the middle). Vertex 0 follows the root alone, 1 sits on the
  // elbow's axis, 2 and 3 turn about the elbow.
  const double c = std::sqrt(0.5);
  const Mesh& middle = bend.frames[2];
  expect_vertex(middle, 0, 0, 0, 2);
  expect_vertex(middle, 1, 1, 0, 2);
  expect_vertex(middle, 2, 1 + c, c, 2);
  expect_vertex(middle, 3, 1 - c, c, 2);
  // The frame's skin has the joints where the frame puts them: the elbow risen with the root,
  // the hand turned 45° about it.
  const auto joint_at = [&](int j) -> Eigen::Vector3f { return middle.skin->inverse_bind_matrices[static_cast<std::size_t>(j)].inverse().block<3, 1>(0, 3); };
  EXPECT_TRUE(joint_at(1).isApprox(Eigen::Vector3f(1, 0, 2), 1e-5f)) << joint_at(1).transpose();
  EXPECT_TRUE(joint_at(2).isApprox(Eigen::Vector3f(static_cast<float>(1 + c), static_cast<float>(c), 2), 1e-5f)) << joint_at(2).transpose();
  // At 0.25 s the cubic is 3s² − 2s³ = 0.15625 of the way; at 1 s the elbow is at 90°.
  expect_vertex(bend.frames[1], 0, 0, 0, 4 * 0.15625);
  expect_vertex(bend.frames[4], 2, 1, 1, 4);
}

TEST(GltfAnimation, StepChannelsJumpAtTheirKeys) {
  test::ScratchDir dir;
  const auto path = dir.write("arm.gltf", test::HandWrittenSkin().json(/*animated=*/true));
  const AnimationFrames jump = sample_gltf_animation(path, 4.0, /*animation=*/1);
  EXPECT_EQ(jump.name, "jump");
  ASSERT_EQ(jump.frames.size(), 3u);  // 0, 0.25, 0.5 s
  expect_vertex(jump.frames[1], 2, 2, 0, 0);
  expect_vertex(jump.frames[2], 2, 2, 0, 5);
  EXPECT_EQ(sample_gltf_animation(path, 100.0, 0, /*max_frames=*/7).frames.size(), 7u);
}

TEST(GltfAnimation, UnskinnedMeshesMoveOnlyWithTheirOwnNode) {
  test::ScratchDir dir;
  std::string json = test::HandWrittenSkin().json(/*animated=*/true);
  json.replace(json.find(R"("mesh": 0, "skin": 0,)"), std::strlen(R"("mesh": 0, "skin": 0,)"), R"("mesh": 0,)");
  const auto path = dir.write("rigid.gltf", json);
  const Mesh rest = read_gltf(path);  // placed by the mesh node's translation (100, 0, 0)
  const AnimationFrames bend = sample_gltf_animation(path, 4.0);
  ASSERT_EQ(bend.frames.size(), 5u);
  // The animation turns joints, not the mesh's node: an unskinned mesh stays where it is.
  for (const Mesh& frame : bend.frames) EXPECT_TRUE(frame.vertices.isApprox(rest.vertices, 1e-6f));
}

TEST(GltfAnimation, FilesWithoutThatAnimationAreOneLineErrors) {
  test::ScratchDir dir;
  const auto still = dir.write("still.gltf", test::HandWrittenSkin().json());
  const std::string none = test::error_message<InvalidInputError>([&] { sample_gltf_animation(still, 30.0); });
  EXPECT_NE(none.find("still.gltf: has no animation"), std::string::npos) << none;
  const auto animated = dir.write("arm.gltf", test::HandWrittenSkin().json(true));
  const std::string third = test::error_message<InvalidInputError>([&] { sample_gltf_animation(animated, 30.0, 2); });
  EXPECT_NE(third.find("arm.gltf: has no animation 2"), std::string::npos) << third;
  const auto junk = dir.write("junk.glb", "glTF\x02");
  EXPECT_NE(test::error_message<ParseError>([&] { sample_gltf_animation(junk, 30.0); }).find("junk.glb"), std::string::npos);
}

}  // namespace
}  // namespace skinpose
