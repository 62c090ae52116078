#include "skinpose/io/zero_ad_io.h"

#include <cstring>
#include <fstream>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <gtest/gtest.h>

#include "skinpose/io/animation.h"
#include "skinpose/io/mesh_io.h"
#include "skinpose/io/zero_ad_skeleton.h"
#include "skinpose/util/error.h"
#include "support/expect_error.h"
#include "support/test_meshes.h"

namespace skinpose {
namespace {

/// Little-endian bytes of a PMD or PSA, written the way the game's exporter lays them out.
class Bytes {
 public:
  template <typename T>
  Bytes& put(T value) {
    bytes_.append(reinterpret_cast<const char*>(&value), sizeof(T));
    return *this;
  }
  Bytes& tag(const char* four) {
    bytes_.append(four, 4);
    return *this;
  }
  /// A bone state: translation, then the rotation's x, y, z, w.
  Bytes& state(float tx, float ty, float tz, float qx = 0, float qy = 0, float qz = 0, float qw = 1) {
    for (const float f : {tx, ty, tz, qx, qy, qz, qw}) put(f);
    return *this;
  }
  void write(const std::filesystem::path& path) const { std::ofstream(path, std::ios::binary) << bytes_; }
  std::string bytes_;
};

/// A triangle on two bones: vertex 0 wholly bone 0, vertex 1 wholly bone 1, vertex 2 half
/// each. Bone 0 rests at the origin, bone 1 at (1, 0, 0).
Bytes triangle_pmd() {
  Bytes b;
  b.tag("PSMD").put<std::uint32_t>(4).put<std::uint32_t>(0).put<std::uint32_t>(3).put<std::uint32_t>(1);
  const float positions[3][3] = {{0, 0, 0}, {1, 0, 0}, {0.5f, 1, 0}};
  const std::uint8_t bones[3][4] = {{0, 255, 255, 255}, {1, 255, 255, 255}, {0, 1, 255, 255}};
  const float weights[3][4] = {{1, 0, 0, 0}, {1, 0, 0, 0}, {0.5f, 0.5f, 0, 0}};
  for (int v = 0; v < 3; ++v) {
    for (const float p : positions[v]) b.put(p);
    for (const float n : {0.0f, 0.0f, 1.0f, 0.0f, 0.0f}) b.put(n);  // normal, one UV
    for (const std::uint8_t bone : bones[v]) b.put(bone);
    for (const float w : weights[v]) b.put(w);
  }
  b.put<std::uint32_t>(1).put<std::uint16_t>(0).put<std::uint16_t>(1).put<std::uint16_t>(2);
  b.put<std::uint32_t>(2).state(0, 0, 0).state(1, 0, 0);
  b.put<std::uint32_t>(0);  // no prop points
  return b;
}

/// Two keys 100 ms apart: bone 1 rises by 1, bone 0 stays.
Bytes rising_psa(std::uint32_t bones = 2) {
  Bytes b;
  b.tag("PSSA").put<std::uint32_t>(1).put<std::uint32_t>(0).put<std::uint32_t>(0).put(100.0f).put(bones).put<std::uint32_t>(2);
  for (std::uint32_t i = 0; i < bones; ++i) b.state(0, 0, 0);
  b.state(0, 0, 0).state(1, 1, 0);
  for (std::uint32_t i = 2; i < bones; ++i) b.state(0, 0, 0);
  return b;
}

TEST(ZeroAdIo, APmdIsItsBindPoseWithItsSkin) {
  test::ScratchDir dir;
  triangle_pmd().write(dir.path("horse.pmd"));
  const Mesh mesh = read_mesh(dir.path("horse.pmd"));
  ASSERT_EQ(mesh.vertex_count(), 3);
  EXPECT_EQ(mesh.triangles.row(0), Eigen::RowVector3i(0, 1, 2));
  ASSERT_TRUE(mesh.skin.has_value());
  EXPECT_EQ(mesh.skin->joint_names, (std::vector<std::string>{"bone0", "bone1"}));
  EXPECT_EQ(mesh.skin->vertex_joints(2, 1), 1);
  EXPECT_FLOAT_EQ(mesh.skin->vertex_weights(2, 1), 0.5f);
  EXPECT_TRUE(mesh.skin->inverse_bind_matrices[1].isApprox(Eigen::Matrix4f(Eigen::Affine3f(Eigen::Translation3f(-1, 0, 0)).matrix())));
}

TEST(ZeroAdIo, ASkeletonFileBesideItNamesTheBonesAndGivesTheirTree) {
  test::ScratchDir dir;
  triangle_pmd().write(dir.path("man.pmd"));
  // A three-bone skeleton first (not this mesh's), then the two-bone one that is.
  std::ofstream(dir.path("man.skeleton.xml")) << R"(<?xml version='1.0'?><skeletons>
    <standard_skeleton id="Three"><bone name="a"><bone name="b"/><bone name="c"/></bone></standard_skeleton>
    <standard_skeleton id="Two"><bone name="hip"><bone name="thigh_L" /></bone></standard_skeleton>
    <skeleton target="Two"><bone name="hip"><target>hip</target></bone></skeleton></skeletons>)";
  const Mesh mesh = read_mesh(dir.path("man.pmd"));
  ASSERT_TRUE(mesh.skin.has_value());
  EXPECT_EQ(mesh.skin->joint_names, (std::vector<std::string>{"hip", "thigh_L"}));
  EXPECT_EQ(mesh.skin->joint_parents, (std::vector<int>{-1, 0}));
}

TEST(ZeroAdIo, ABrokenSkeletonFileIsAOneLineError) {
  EXPECT_FALSE(standard_skeleton("<standard_skeleton><bone name=\"a\"/></standard_skeleton>", 2, "s.xml").has_value());
  for (const std::string xml : {"<standard_skeleton><bone name=\"a\"></standard_skeleton>", "<standard_skeleton><bone/></standard_skeleton>",
                                "<standard_skeleton><bone name=\"a\"/>", "<standard_skeleton></bone></standard_skeleton>"}) {
    const std::string message = test::error_message<ParseError>([&] { standard_skeleton(xml, 1, "s.xml"); });
    EXPECT_EQ(message.rfind("s.xml: ", 0), 0u) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(ZeroAdIo, ItsAnimationsAreThePsaFilesNamedAfterIt) {
  test::ScratchDir dir;
  triangle_pmd().write(dir.path("horse.pmd"));
  rising_psa().write(dir.path("horse_walk.psa"));
  rising_psa().write(dir.path("horse_gallop.psa"));
  rising_psa().write(dir.path("wolf_walk.psa"));  // another mesh's
  ASSERT_EQ(pmd_animations(dir.path("horse.pmd")), (std::vector<std::filesystem::path>{dir.path("horse_gallop.psa"), dir.path("horse_walk.psa")}));
  ASSERT_TRUE(is_animation_extension(".pmd"));
  const AnimationFrames played = sample_animation(dir.path("horse.pmd"), 20.0, 1);
  ASSERT_EQ(played.frames.size(), 3u);  // 0, 50 and 100 ms
  EXPECT_EQ(played.name, "horse_walk");
  const Mesh& last = played.frames.back();
  EXPECT_TRUE(last.vertices.row(0).isApprox(Eigen::RowVector3f(0, 0, 0)));
  EXPECT_TRUE(last.vertices.row(1).isApprox(Eigen::RowVector3f(1, 1, 0)));     // bone 1's vertex rose with it
  EXPECT_TRUE(last.vertices.row(2).isApprox(Eigen::RowVector3f(0.5f, 1.5f, 0)));  // half of it
  EXPECT_NEAR(played.frames[1].vertices(1, 1), 0.5f, 1e-6f);                    // half way at 50 ms
  // Each frame's skin is bound to its pose: its bones' origins where the frame puts them.
  ASSERT_TRUE(last.skin.has_value());
  const Mesh rest = read_pmd(dir.path("horse.pmd"));
  EXPECT_EQ(last.skin->vertex_weights, rest.skin->vertex_weights);
  const auto origin = [](const Skin& skin, std::size_t b) -> Eigen::Vector3f { return skin.inverse_bind_matrices[b].inverse().block<3, 1>(0, 3); };
  EXPECT_TRUE((origin(*last.skin, 1) - origin(*rest.skin, 1)).isApprox(last.vertices.row(1).transpose() - rest.vertices.row(1).transpose(), 1e-5f));
}

TEST(ZeroAdIo, BrokenFilesAreOneLineErrors) {
  test::ScratchDir dir;
  Bytes cut = triangle_pmd();
  cut.bytes_.resize(60);
  cut.write(dir.path("cut.pmd"));
  EXPECT_THROW(read_pmd(dir.path("cut.pmd")), ParseError);
  Bytes old = triangle_pmd();
  old.bytes_[4] = 9;  // version 9
  old.write(dir.path("old.pmd"));
  EXPECT_THROW(read_pmd(dir.path("old.pmd")), ParseError);
  triangle_pmd().write(dir.path("horse.pmd"));
  EXPECT_THROW(sample_animation(dir.path("horse.pmd"), 10.0), InvalidInputError);  // no .psa beside it
  rising_psa(5).write(dir.path("horse_walk.psa"));
  EXPECT_THROW(sample_animation(dir.path("horse.pmd"), 10.0), InvalidInputError);  // 5 bones for a 2-bone mesh
}

// Two inputs the pmd and psa fuzz targets found (fuzz/corpus/pmd|psa/regression-*).
TEST(ZeroAdIo, AVertexCountBeyondTheFileIsRefusedBeforeAnythingIsAllocated) {
  test::ScratchDir dir;
  Bytes claim = triangle_pmd();
  const std::uint32_t vertices = 11'599'872;  // the finding's: 560 MB of vertex data in a 150-byte file
  std::memcpy(claim.bytes_.data() + 12, &vertices, sizeof(vertices));
  claim.write(dir.path("claim.pmd"));
  const std::string message = test::error_message<ParseError>([&] { read_pmd(dir.path("claim.pmd")); });
  EXPECT_EQ(message, dir.path("claim.pmd").string() + ": 11599872 vertices do not fit in the file");
}

TEST(ZeroAdIo, AFrameLengthOfAgesPlaysAtMostTheFramesAskedFor) {
  test::ScratchDir dir;
  triangle_pmd().write(dir.path("horse.pmd"));
  Bytes clip = rising_psa();
  const float frame_ms = 1.8e18f;  // the finding's: 10^16 frames at 10 per second, past an int
  std::memcpy(clip.bytes_.data() + 16, &frame_ms, sizeof(frame_ms));
  clip.write(dir.path("horse_walk.psa"));
  EXPECT_EQ(sample_pmd_animation(dir.path("horse.pmd"), 10.0, 0, 7).frames.size(), 7u);
}

}  // namespace
}  // namespace skinpose
