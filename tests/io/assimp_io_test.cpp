#include "skinpose/io/assimp_io.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "skinpose/io/gltf_io.h"
#include "skinpose/mesh/geometry.h"
#include "skinpose/mesh/weld.h"
#include "skinpose/util/error.h"
#include "skinpose/util/notice.h"
#include "support/expect_error.h"
#include "support/lying_body_gltf.h"
#include "support/sanitizers.h"
#include "support/test_meshes.h"

namespace skinpose {
namespace {

/// A unit quad in the XZ plane as one Collada polylist, under a node moved by +2 in Y.
constexpr const char* kQuadCollada = R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>Y_UP</up_axis></asset>
  <library_geometries>
    <geometry id="quad" name="quad"><mesh>
      <source id="quad-positions">
        <float_array id="quad-positions-array" count="12">0 0 0  1 0 0  1 0 1  0 0 1</float_array>
        <technique_common><accessor source="#quad-positions-array" count="4" stride="3">
          <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
        </accessor></technique_common>
      </source>
      <vertices id="quad-vertices"><input semantic="POSITION" source="#quad-positions"/></vertices>
      <polylist count="1"><input semantic="VERTEX" source="#quad-vertices" offset="0"/>
        <vcount>4</vcount><p>0 3 2 1</p></polylist>
    </mesh></geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene"><node id="n" name="n"><matrix>1 0 0 0  0 1 0 2  0 0 1 0  0 0 0 1</matrix>
      <instance_geometry url="#quad"/></node></visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)";

TEST(AssimpIo, ReadsColladaWithNodeTransform) {
  test::ScratchDir dir;
  const Mesh mesh = read_with_assimp(dir.write("quad.dae", kQuadCollada));
  EXPECT_EQ(mesh.triangle_count(), 2);
  EXPECT_DOUBLE_EQ(surface_area(mesh), 1.0);
  EXPECT_TRUE((mesh.vertices.col(1).array() == 2.0f).all());  // node moved it up by 2
  EXPECT_FALSE(mesh.skin.has_value());
  // However the importer split corners, welding recovers the quad's four corners.
  EXPECT_EQ(weld_vertices(mesh).mesh.vertex_count(), 4);
}

/// The largest distance from a point of `a` to its nearest in `b`.
float farthest_from(const Vertices& a, const Vertices& b) {
  float farthest = 0;
  for (Eigen::Index i = 0; i < a.rows(); ++i) farthest = std::max(farthest, (b.rowwise() - a.row(i)).rowwise().norm().minCoeff());
  return farthest;
}

// As viewers show a skinned mesh: every bone's world matrix times its offset (the inverse
// bind), whatever the stored positions and the mesh node's own transform; the skin is bound
// to that pose. glTF, read by assimp rather than by our glTF reader, stands for FBX, DAE and
// X, which the same code places.
TEST(AssimpIo, ASkinnedCharacterIsReadInThePoseItsBonesShowWithItsSkinBoundThere) {
  test::ScratchDir dir;
  const double half = std::sqrt(0.5);
  const Mesh read = read_with_assimp(test::lying_body_gltf(dir, {-half, 0, 0, half}));  // stored Z-up, shown Y-up
  const Mesh upright = test::skinned_ellipsoid_body();
  EXPECT_LT(farthest_from(read.vertices, upright.vertices), 1e-4f);
  EXPECT_LT(farthest_from(upright.vertices, read.vertices), 1e-4f);
  ASSERT_TRUE(read.skin.has_value());
  for (int j = 0; j < upright.skin->joint_count(); ++j) {
    const auto& names = read.skin->joint_names;
    const auto found = std::find(names.begin(), names.end(), upright.skin->joint_names[static_cast<std::size_t>(j)]);
    ASSERT_NE(found, names.end()) << upright.skin->joint_names[static_cast<std::size_t>(j)];
    const auto k = static_cast<std::size_t>(found - names.begin());
    const Eigen::Vector3f read_joint = read.skin->inverse_bind_matrices[k].inverse().topRightCorner<3, 1>();
    const Eigen::Vector3f upright_joint = upright.skin->inverse_bind_matrices[static_cast<std::size_t>(j)].inverse().topRightCorner<3, 1>();
    EXPECT_LT((read_joint - upright_joint).norm(), 1e-4f) << *found;
  }
}

TEST(AssimpIo, EachNodeWithMeshesIsAnObjectNamedAsTheNode) {
  test::ScratchDir dir;
  Mesh hair = test::icosphere(0);
  hair.vertices.col(1).array() += 3.0f;
  const Mesh scene = test::merged_objects({{"body", test::icosphere(1)}, {"hair", hair}});
  write_gltf(dir.path("scene.glb"), scene);
  const Mesh read = read_with_assimp(dir.path("scene.glb"));
  ASSERT_EQ(read.objects.size(), 2u);
  EXPECT_EQ(read.objects[0].name, "body");
  EXPECT_EQ(read.objects[1].name, "hair");
  const Vertices read_hair = read.vertices.middleRows(read.objects[1].first_vertex, read.objects[1].vertex_count);
  EXPECT_LT(farthest_from(read_hair, hair.vertices), 1e-5f);
  EXPECT_LT(farthest_from(hair.vertices, read_hair), 1e-5f);
}

TEST(AssimpIo, KnowsItsExtensions) {
  EXPECT_TRUE(is_assimp_extension(".fbx"));
  EXPECT_TRUE(is_assimp_extension(".dae"));
  EXPECT_FALSE(is_assimp_extension(".obj"));  // read by our own strict reader
}

TEST(AssimpIo, BrokenFileIsParseErrorNamingIt) {
  test::ScratchDir dir;
  const auto path = dir.write("broken.dae", "<?xml version=\"1.0\"?><COLLADA><library_geometries>");
  const std::string message = test::error_message<ParseError>([&] { read_with_assimp(path); });
  EXPECT_TRUE(test::starts_with(message, path.string() + ": not a readable mesh file")) << message;
  EXPECT_THROW(read_with_assimp(dir.path("missing.fbx")), IoError);
}

// Assimp runs in a child process: its runaway allocations (this 700-byte file makes its
// COLLADA parser reserve 3.6 GB for the declared float count) stop at the memory limit
// there, and the caller gets one line.
TEST(AssimpIo, AReaderRunningPastItsMemoryLimitIsAOneLineErrorAndTheCallerGoesOn) {
  test::ScratchDir dir;
  std::string collada = kQuadCollada;
  const std::string declared = "count=\"12\">";
  collada.replace(collada.find(declared), declared.size(), "count=\"900000000\">");
  const auto path = dir.write("greedy.dae", collada);
  ::setenv("SKINPOSE_READER_MEMORY_MB", "256", 1);
  const std::string message = test::error_message<ParseError>([&] { read_with_assimp(path); });
  ::unsetenv("SKINPOSE_READER_MEMORY_MB");
  EXPECT_EQ(message, path.string() + (test::kUnderAddressSanitizer ? ": assimp stopped without an answer (exit status 1)"
                                                                   : ": assimp needed more than 256 MB to read it (SKINPOSE_READER_MEMORY_MB raises the limit)"));
  EXPECT_EQ(read_with_assimp(dir.write("quad.dae", kQuadCollada)).triangle_count(), 2);
}

// Two inputs the assimp fuzz target found (fuzz/corpus/assimp/regression-*), each one edit
// of its seed triangle: Debian's assimp 5.2.5 dereferences null on a float_array count of
// "`", and allocates without end (3 GB in 18 s when let) on the index "L".
constexpr const char* kTriangleCollada =
    R"(<?xml version="1.0"?><COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1"><library_geometries>)"
    R"(<geometry id="g"><mesh><source id="p"><float_array id="pa" count="9">0 0 0 1 0 0 0 1 0</float_array><technique_common>)"
    R"(<accessor source="#pa" count="3" stride="3"><param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>)"
    R"(</accessor></technique_common></source><vertices id="v"><input semantic="POSITION" source="#p"/></vertices><triangles count="1">)"
    R"(<input semantic="VERTEX" source="#v" offset="0"/><p>0 1 2</p></triangles></mesh></geometry></library_geometries>)"
    R"(<library_visual_scenes><visual_scene id="s"><node><instance_geometry url="#g"/></node></visual_scene></library_visual_scenes>)"
    R"(<scene><instance_visual_scene url="#s"/></scene></COLLADA>)";

TEST(AssimpIo, FilesThatCrashAssimpOrExhaustItsMemoryAreOneLineErrors) {
  test::ScratchDir dir;
  const auto edited = [&](const std::string& name, const std::string& from, const std::string& to) {
    std::string text = kTriangleCollada;
    text.replace(text.find(from), from.size(), to);
    return dir.write(name, text);
  };
  EXPECT_EQ(read_with_assimp(dir.write("triangle.dae", kTriangleCollada)).triangle_count(), 1);
  const auto crashing = edited("crashing.dae", R"(count="9")", R"(count="`")");
  EXPECT_EQ(test::error_message<ParseError>([&] { read_with_assimp(crashing); }), crashing.string() + ": assimp crashed reading it (Segmentation fault)");
  const auto greedy = edited("greedy.dae", "<p>0 1 2</p>", "<p>L 1 2</p>");
  ::setenv("SKINPOSE_READER_MEMORY_MB", "256", 1);
  const std::string message = test::error_message<ParseError>([&] { read_with_assimp(greedy); });
  ::unsetenv("SKINPOSE_READER_MEMORY_MB");
  EXPECT_EQ(message, greedy.string() + (test::kUnderAddressSanitizer ? ": assimp stopped without an answer (exit status 1)"
                                                                    : ": assimp needed more than 256 MB to read it (SKINPOSE_READER_MEMORY_MB raises the limit)"));
}

// minetest_game's player (player_api/models/character.b3d; model by MirceaKitsune and others,
// CC BY-SA 3.0), read where Debian's minetest-data puts it: a blocky figure of boxes whose
// animation has keys at frame 221 of 220, which assimp's validation alone would refuse.
TEST(AssimpIo, KeysPastTheAnimationsEndAreMovedWithANote) {
  const std::filesystem::path character = "/usr/share/games/minetest/games/minetest_game/mods/player_api/models/character.b3d";
  if (!std::filesystem::exists(character)) GTEST_SKIP() << "minetest-data not installed (apt-get install minetest-data)";
  std::vector<std::string> notes;
  set_notice_sink([&](std::string_view note) { notes.emplace_back(note); });
  const Mesh mesh = read_with_assimp(character);
  set_notice_sink({});
  EXPECT_EQ(mesh.vertex_count(), 252);
  EXPECT_EQ(mesh.triangle_count(), 84);
  ASSERT_TRUE(mesh.skin.has_value());
  EXPECT_EQ(mesh.skin->joint_count(), 6);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("character.b3d: 18 animation keys past the animation's end moved to its end"), std::string::npos) << notes[0];
}

}  // namespace
}  // namespace skinpose
