#include "skinpose/render/mesh_renderer.h"

#include <algorithm>

#include <gtest/gtest.h>

#include "skinpose/util/error.h"
#include "skinpose/util/read_file.h"
#include "support/test_meshes.h"

namespace skinpose {
namespace {

/// The top-left pixel is empty in every test image here: it defines the background.
bool is_background(const Image& image, int x, int y) {
  return std::equal(image.pixel(x, y), image.pixel(x, y) + 3, image.pixel(0, 0));
}

TEST(MeshRenderer, DrawsEachMeshInItsOwnPanel) {
  const Mesh sphere = test::icosphere(3);
  Mesh small = sphere;
  small.vertices *= 0.25f;
  RenderOptions options;
  options.panel_width = 100;
  options.panel_height = 150;
  const Image image = render_panels({{&sphere, {}}, {&small, {}}}, options);
  ASSERT_EQ(image.width, 200);
  ASSERT_EQ(image.height, 150);
  EXPECT_FALSE(is_background(image, 50, 75));   // the sphere's middle
  EXPECT_TRUE(is_background(image, 99, 149));   // the far corner of the first panel
  EXPECT_FALSE(is_background(image, 150, 75)); // the small sphere's middle
  // Shared scale: the small sphere covers about 1/16 of the big one's pixels.
  int big = 0, little = 0;
  for (int y = 0; y < 150; ++y) {
    for (int x = 0; x < 100; ++x) big += !is_background(image, x, y), little += !is_background(image, x + 100, y);
  }
  EXPECT_NEAR(static_cast<double>(little) / big, 1.0 / 16.0, 0.015);
}

TEST(MeshRenderer, VertexColoursShowAndPngIsWritten) {
  const Mesh sphere = test::icosphere(2);
  VertexColors red = VertexColors::Zero(sphere.vertex_count(), 3);
  red.col(0).setOnes();
  const Image image = render_panels({{&sphere, red}}, {});
  const std::uint8_t* middle = image.pixel(image.width / 2, image.height / 2);
  EXPECT_GT(middle[0], 100);
  EXPECT_EQ(middle[1], 0);
  test::ScratchDir dir;
  write_png(dir.path("a.png"), image);
  EXPECT_EQ(read_file_bytes(dir.path("a.png")).substr(1, 3), "PNG");
  EXPECT_THROW(render_panels({}, {}), InvalidInputError);
}

TEST(MeshRenderer, JointColoursDiffer) {
  for (int j = 1; j < 24; ++j) EXPECT_GT((joint_color(j) - joint_color(j - 1)).norm(), 0.1f);
}

}  // namespace
}  // namespace skinpose
