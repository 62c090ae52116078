#include "skinpose/io/assimp_animation.h"

#include <algorithm>

#include <cmath>
#include <filesystem>

#include <Eigen/LU>
#include <gtest/gtest.h>

#include "skinpose/io/animation.h"
#include "skinpose/io/gltf_animation.h"
#include "skinpose/io/mesh_io.h"
#include "skinpose/util/error.h"
#include "support/expect_error.h"
#include "support/hand_written_gltf.h"
#include "support/test_meshes.h"

namespace skinpose {
namespace {

// Two players written apart, assimp's node channels and our glTF one, pose the hand-written
// arm alike where their interpolations agree: at the keys, and halfway, where the root's
// cubic with zero tangents is at 0.5 as a linear key would be.
TEST(AssimpAnimation, PosesTheHandWrittenArmAsTheGltfPlayerDoes) {
  test::ScratchDir dir;
  const auto path = dir.write("arm.gltf", test::HandWrittenSkin().json(/*animated=*/true));
  const AnimationFrames ours = sample_gltf_animation(path, 4.0);
  const AnimationFrames theirs = sample_assimp_animation(path, 4.0);
  EXPECT_EQ(theirs.name, "bend");
  ASSERT_EQ(theirs.frames.size(), ours.frames.size());
  for (std::size_t f : {0u, 2u, 4u}) {
    EXPECT_NEAR(theirs.times[f], ours.times[f], 1e-9);
    ASSERT_EQ(theirs.frames[f].vertex_count(), ours.frames[f].vertex_count());
    EXPECT_TRUE(theirs.frames[f].vertices.isApprox(ours.frames[f].vertices, 1e-4f)) << "frame " << f << "\n"
                                                                                     << theirs.frames[f].vertices << "\nvs\n"
                                                                                     << ours.frames[f].vertices;
    // Both bind the frame's skin to its pose: the same joints where the frame puts them.
    ASSERT_TRUE(theirs.frames[f].skin.has_value());
    ASSERT_TRUE(ours.frames[f].skin.has_value());
    for (int j = 0; j < ours.frames[f].skin->joint_count(); ++j) {
      const std::string& name = ours.frames[f].skin->joint_names[static_cast<std::size_t>(j)];
      const auto& names = theirs.frames[f].skin->joint_names;
      const auto found = std::find(names.begin(), names.end(), name);
      if (found == names.end()) continue;  // assimp keeps only the bones that weight a vertex
      const auto at = [](const Skin& skin, std::size_t k) -> Eigen::Vector3f { return skin.inverse_bind_matrices[k].inverse().block<3, 1>(0, 3); };
      EXPECT_TRUE(at(*theirs.frames[f].skin, static_cast<std::size_t>(found - names.begin())).isApprox(at(*ours.frames[f].skin, static_cast<std::size_t>(j)), 1e-4f))
          << name << " at frame " << f;
    }
  }
}

TEST(AssimpAnimation, FilesWithoutAnAnimationAreOneLineErrors) {
  test::ScratchDir dir;
  const auto still = dir.write("still.gltf", test::HandWrittenSkin().json());
  const std::string none = test::error_message<InvalidInputError>([&] { sample_assimp_animation(still, 30.0); });
  EXPECT_NE(none.find("still.gltf: has no animation"), std::string::npos) << none;
  const auto animated = dir.write("arm.gltf", test::HandWrittenSkin().json(true));
  EXPECT_NE(test::error_message<InvalidInputError>([&] { sample_assimp_animation(animated, 30.0, 7); }).find("has no animation 7"), std::string::npos);
  const auto obj = dir.write("box.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const std::string plain = test::error_message<InvalidInputError>([&] { sample_animation(obj, 30.0); });
  EXPECT_NE(plain.find("box.obj: a '.obj' file holds no animation"), std::string::npos) << plain;
}

// minetest's player (Debian's minetest-data, CC BY-SA 3.0): 220 keyed frames, 60 ticks per
// second by its file (stand, lay, walk, mine, walk-mine, sit, one after another). Its arms
// and legs swing; its vertices stay.
TEST(AssimpAnimation, TheMinetestPlayerWalks) {
  const std::filesystem::path character = "/usr/share/games/minetest/games/minetest_game/mods/player_api/models/character.b3d";
  if (!std::filesystem::exists(character)) GTEST_SKIP() << "minetest-data not installed (apt-get install minetest-data)";
  const Mesh rest = read_mesh(character);
  const AnimationFrames frames = sample_animation(character, 10.0);
  ASSERT_EQ(frames.frames.size(), 37u);  // 3.67 s
  double largest = 0;
  for (const Mesh& frame : frames.frames) {
    ASSERT_EQ(frame.vertex_count(), rest.vertex_count());
    EXPECT_EQ(frame.triangles, rest.triangles);
    largest = std::max(largest, static_cast<double>((frame.vertices - rest.vertices).rowwise().norm().maxCoeff()));
  }
  EXPECT_GT(largest, 2.0);  // a limb swings by more than an eighth of its 17-unit height
  EXPECT_LT(largest, 40.0);
}

}  // namespace
}  // namespace skinpose
