#include "skinpose/io/mesh_bytes.h"

#include <string>

#include <gtest/gtest.h>

#include "skinpose/util/error.h"
#include "support/expect_error.h"
#include "support/test_meshes.h"

namespace skinpose {
namespace {

Mesh textured_skinned_grid() {
  Mesh mesh = test::grid(3, 2);
  mesh.skin = test::chain_skin(mesh.vertex_count(), 3);
  mesh.skin->inverse_bind_matrices[1](0, 3) = -0.25f;
  mesh.texcoords = TexCoords::Random(5, 2);
  mesh.triangle_texcoords = Triangles::Constant(mesh.triangle_count(), 3, 4);
  mesh.triangle_texcoords(0, 1) = -1;
  mesh.format_y_up_z_front = true;
  mesh.objects = {{"trunk", 0, 6, 0, 6}, {"arm", 6, 6, 6, 6}};
  return mesh;
}

TEST(MeshBytes, AMeshWithItsSkinRoundTripsExactly) {
  const Mesh mesh = textured_skinned_grid();
  ByteWriter out;
  put_mesh(out, mesh);
  ByteReader in(out.bytes(), "bytes");
  const Mesh back = get_mesh(in);
  EXPECT_TRUE(in.at_end());
  EXPECT_EQ(back.vertices, mesh.vertices);
  EXPECT_EQ(back.triangles, mesh.triangles);
  EXPECT_EQ(back.texcoords, mesh.texcoords);
  EXPECT_EQ(back.triangle_texcoords, mesh.triangle_texcoords);
  EXPECT_TRUE(back.format_y_up_z_front);
  ASSERT_EQ(back.objects.size(), 2u);
  EXPECT_EQ(back.objects[1].name, "arm");
  EXPECT_EQ(back.objects[1].first_vertex, 6);
  EXPECT_EQ(back.objects[1].triangle_count, 6);
  ASSERT_TRUE(back.skin.has_value());
  EXPECT_EQ(back.skin->joint_names, mesh.skin->joint_names);
  EXPECT_EQ(back.skin->joint_parents, mesh.skin->joint_parents);
  ASSERT_EQ(back.skin->inverse_bind_matrices.size(), 3u);
  EXPECT_EQ(back.skin->inverse_bind_matrices[1], mesh.skin->inverse_bind_matrices[1]);
  EXPECT_EQ(back.skin->vertex_joints, mesh.skin->vertex_joints);
  EXPECT_EQ(back.skin->vertex_weights, mesh.skin->vertex_weights);
}

TEST(MeshBytes, AnAnimationRoundTripsAndACutOneIsAParseError) {
  AnimationFrames animation;
  animation.name = "walk";
  animation.times = {0.0, 0.1};
  animation.frames = {test::cube(), test::icosphere(1)};
  ByteWriter out;
  put_animation(out, animation);
  const std::string bytes = out.take();
  ByteReader in(bytes, "bytes");
  const AnimationFrames back = get_animation(in);
  EXPECT_EQ(back.name, "walk");
  EXPECT_EQ(back.times, animation.times);
  ASSERT_EQ(back.frames.size(), 2u);
  EXPECT_EQ(back.frames[1].vertices, animation.frames[1].vertices);
  EXPECT_FALSE(back.frames[1].skin.has_value());
  for (std::size_t cut : {std::size_t{3}, bytes.size() / 2, bytes.size() - 1}) {
    ByteReader short_reader(std::string_view(bytes).substr(0, cut), "bytes");
    EXPECT_THROW(get_animation(short_reader), ParseError) << cut;
  }
}

}  // namespace
}  // namespace skinpose
