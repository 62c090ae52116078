#include "skinpose/io/mesh_io.h"

#include "skinpose/io/assimp_io.h"

#include <gtest/gtest.h>

#include "skinpose/util/error.h"
#include "support/expect_error.h"
#include "support/mesh_matchers.h"
#include "support/test_meshes.h"

namespace skinpose {
namespace {

class MeshIoRoundTrip : public ::testing::TestWithParam<const char*> {};

TEST_P(MeshIoRoundTrip, DispatchesByExtensionAndKeepsGeometry) {
  test::ScratchDir dir;
  const Mesh mesh = test::with_arbitrary_floats(test::icosphere(1));
  write_mesh(dir.path(GetParam()), mesh);
  EXPECT_TRUE(test::same_geometry(mesh, read_mesh(dir.path(GetParam()))));
}

INSTANTIATE_TEST_SUITE_P(Formats, MeshIoRoundTrip, ::testing::Values("a.obj", "b.ply", "c.off", "d.glb", "e.gltf", "F.OBJ"));

TEST(MeshIo, MissingFileAndDirectoryAreIoErrors) {
  test::ScratchDir dir;
  // Whatever reader the extension picks, and for .pmd before the file's tag says whose it is.
  for (const char* name : {"nope.obj", "nope.glb", "nope.pmd", "nope.fbx"}) {
    const std::string message = test::error_message<IoError>([&] { read_mesh(dir.path(name)); });
    EXPECT_EQ(message, dir.path(name).string() + ": no such file");
  }
  std::filesystem::create_directory(dir.path("folder.obj"));
  EXPECT_THROW(read_mesh(dir.path("folder.obj")), IoError);
}

TEST(MeshIo, UnknownExtensionIsIoError) {
  test::ScratchDir dir;
  const auto path = dir.write("mesh.xyz", "1 2 3\n");
  const std::string message = test::error_message<IoError>([&] { read_mesh(path); });
  EXPECT_TRUE(test::starts_with(message, path.string() + ": unknown mesh format '.xyz'"));
  EXPECT_THROW(write_mesh(dir.path("out.stl"), test::cube()), IoError);
  // A .pmd that is not 0 A.D.'s (MikuMikuDance's starts "Pmd"), where assimp reads no .pmd.
  if (!is_assimp_extension(".pmd")) {
    const auto other = dir.write("model.pmd", "Pmd not a PSMD file");
    EXPECT_TRUE(test::starts_with(test::error_message<IoError>([&] { read_mesh(other); }), other.string() + ": unknown mesh format '.pmd'"));
  }
}

TEST(MeshIo, FailedWriteLeavesNoFileBehind) {
  test::ScratchDir dir;
  EXPECT_THROW(write_mesh(dir.path("missing-folder/out.obj"), test::cube()), IoError);
  Mesh broken = test::cube();
  broken.vertices(3, 1) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(write_mesh(dir.path("nan.obj"), broken), InvalidInputError);
  EXPECT_TRUE(std::filesystem::is_empty(dir.path("")));
}

}  // namespace
}  // namespace skinpose
