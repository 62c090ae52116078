#include "skinpose/mesh/mesh_info.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/test_meshes.h"

namespace skinpose {
namespace {

TEST(MeshInfo, CubeWithHoleIsOpenWithOneComponent) {
  const MeshInfo info = describe_mesh(test::cube(/*open_top=*/true), "open.obj");
  EXPECT_EQ(info.vertices, 8);
  EXPECT_EQ(info.triangles, 10);
  EXPECT_EQ(info.edges, 17);
  EXPECT_EQ(info.components, 1);
  EXPECT_EQ(info.boundary_edges, 4);
  EXPECT_FALSE(info.closed);
  EXPECT_DOUBLE_EQ(info.surface_area, 5.0);
  EXPECT_EQ(info.skin_joints, 0);
}

TEST(MeshInfo, JsonCarriesEveryField) {
  const nlohmann::json json = nlohmann::json::parse(mesh_info_json(describe_mesh(test::two_tetrahedra(), "two.obj")));
  EXPECT_EQ(json["file"], "two.obj");
  EXPECT_EQ(json["vertices"], 8);
  EXPECT_EQ(json["components"], 2);
  EXPECT_EQ(json["closed"], true);
  EXPECT_EQ(json["euler_characteristic"], 4);
  EXPECT_EQ(json["skin"], false);
  EXPECT_EQ(json["bounds"]["max"][0], 6.0);
}

TEST(MeshInfo, TextNamesSkinJointCount) {
  Mesh mesh = test::cube();
  mesh.skin = test::chain_skin(8, 3);
  const std::string text = mesh_info_text(describe_mesh(mesh, "rigged.glb"));
  EXPECT_NE(text.find("skin          3 joints"), std::string::npos) << text;
  EXPECT_NE(text.find("closed        yes"), std::string::npos) << text;
  EXPECT_EQ(text.find("objects"), std::string::npos) << text;  // one object: nothing to say
  const Mesh scene = test::merged_objects({{"body", test::cube()}, {"hair", test::cube()}});
  EXPECT_NE(mesh_info_text(describe_mesh(scene, "scene.glb")).find("objects       2: body, hair"), std::string::npos);
  EXPECT_EQ(nlohmann::json::parse(mesh_info_json(describe_mesh(scene, "scene.glb")))["objects"][1], "hair");
}

}  // namespace
}  // namespace skinpose
