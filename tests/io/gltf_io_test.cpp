#include "skinpose/io/gltf_io.h"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <vector>

#include <Eigen/LU>
#include <assimp/Importer.hpp>
#include <assimp/scene.h>
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "skinpose/mesh/canonical_frame.h"
#include "skinpose/util/error.h"
#include "skinpose/util/read_file.h"
#include "support/expect_error.h"
#include "support/hand_written_gltf.h"
#include "support/lying_body_gltf.h"
#include "support/mesh_matchers.h"
#include "support/test_meshes.h"

namespace skinpose {
namespace {

TEST(GltfIo, ReadsAHandWrittenSkinExactly) {
  test::ScratchDir dir;
  const test::HandWrittenSkin expected;
  const Mesh mesh = read_gltf(dir.write("arm.gltf", expected.json()));
  ASSERT_EQ(mesh.vertex_count(), 4);
  ASSERT_EQ(mesh.triangle_count(), 2);
  // The skinned node's translation is ignored, as the glTF spec says.
  for (int k = 0; k < 12; ++k) EXPECT_EQ(mesh.vertices.data()[k], expected.positions[k]);
  EXPECT_EQ(mesh.triangles.row(1), Eigen::RowVector3i(1, 2, 3));
  ASSERT_TRUE(mesh.skin.has_value());
  const Skin& skin = *mesh.skin;
  EXPECT_EQ(skin.joint_names, (std::vector<std::string>{"root", "elbow", "hand"}));
  EXPECT_EQ(skin.joint_parents, (std::vector<int>{-1, 0, 1}));
  for (int joint = 0; joint < 3; ++joint) {
    for (int k = 0; k < 16; ++k) EXPECT_EQ(skin.inverse_bind_matrices[joint].data()[k], expected.inverse_bind[16 * joint + k]);
  }
  ASSERT_EQ(skin.vertex_weights.cols(), 4);
  for (int v = 0; v < 4; ++v) {
    for (int k = 0; k < 4; ++k) {
      EXPECT_EQ(skin.vertex_weights(v, k), expected.weights[4 * v + k]);
      EXPECT_EQ(skin.vertex_joints(v, k), expected.joints[4 * v + k]);
    }
  }
}

TEST(GltfIo, ASkinnedCharacterUnderARotatedRootStandsAsTheViewerShowsIt) {
  test::ScratchDir dir;
  const double half = std::sqrt(0.5);
  const Mesh read = read_gltf(test::lying_body_gltf(dir, {-half, 0, 0, half}));  // −90° about X: Z-up → Y-up
  const Mesh upright = test::skinned_ellipsoid_body();
  ASSERT_EQ(read.vertex_count(), upright.vertex_count());
  EXPECT_LT((read.vertices - upright.vertices).cwiseAbs().maxCoeff(), 1e-5f);
  // The skin is bound to the pose shown: its joints stand where the body does.
  for (int j = 0; j < upright.skin->joint_count(); ++j) {
    const Eigen::Vector3f read_joint = read.skin->inverse_bind_matrices[j].inverse().topRightCorner<3, 1>();
    const Eigen::Vector3f upright_joint = upright.skin->inverse_bind_matrices[j].inverse().topRightCorner<3, 1>();
    EXPECT_LT((read_joint - upright_joint).norm(), 1e-5f) << j;
  }
  const Orientation found = detect_orientation(read);
  EXPECT_EQ(found.source, Orientation::Source::skeleton);
  EXPECT_EQ(axis_name(found.up) + axis_name(found.front), "+y+z");
}

TEST(GltfIo, ASkinnedCharacterWithZUpDataAndNoRootTurnIsFoundZUp) {
  test::ScratchDir dir;
  const Mesh read = read_gltf(test::lying_body_gltf(dir, {0, 0, 0, 1}));
  const Orientation found = detect_orientation(read);
  EXPECT_EQ(found.source, Orientation::Source::skeleton);  // the skeleton beats glTF's own convention
  EXPECT_EQ(axis_name(found.up) + axis_name(found.front), "+z-y");
  const Vertices canonical = to_canonical(canonical_frame(read, {.detect_axes = true}, "lying"), read.vertices);
  const Mesh upright = test::skinned_ellipsoid_body();
  const Vertices expected = to_canonical(canonical_frame(upright, {}, "upright"), upright.vertices);
  EXPECT_LT((canonical - expected).cwiseAbs().maxCoeff(), 1e-4f);
}

TEST(GltfIo, UnskinnedNodeTransformsAreApplied) {
  test::ScratchDir dir;
  std::string json = test::HandWrittenSkin().json();
  json.replace(json.find(R"("mesh": 0, "skin": 0,)"), std::strlen(R"("mesh": 0, "skin": 0,)"), R"("mesh": 0,)");
  const Mesh mesh = read_gltf(dir.write("moved.gltf", json));
  EXPECT_FALSE(mesh.skin.has_value());
  EXPECT_EQ(mesh.vertices(1, 0), 101.0f);
}

Mesh skinned_icosphere() {
  Mesh mesh = test::with_arbitrary_floats(test::icosphere(1));
  Skin skin;
  skin.joint_names = {"pelvis", "spine", "head"};
  skin.joint_parents = {-1, 0, 1};
  for (int j = 0; j < 3; ++j) {
    Eigen::Matrix4f inverse_bind = Eigen::Matrix4f::Identity();
    inverse_bind(1, 3) = -0.5f * static_cast<float>(j);
    skin.inverse_bind_matrices.push_back(inverse_bind);
  }
  skin.vertex_joints = JointIndices::Zero(mesh.vertex_count(), 5);
  skin.vertex_weights = JointWeights::Zero(mesh.vertex_count(), 5);
  for (int v = 0; v < mesh.vertex_count(); ++v) {
    skin.vertex_joints.row(v) << v % 3, (v + 1) % 3, (v + 2) % 3, 0, 1;
    skin.vertex_weights.row(v) << 0.5f, 0.25f, 0.125f, 0.0625f, 0.0625f;
  }
  mesh.skin = skin;
  return mesh;
}

class GltfRoundTrip : public ::testing::TestWithParam<const char*> {};

TEST_P(GltfRoundTrip, KeepsGeometryAndSkinExactly) {
  test::ScratchDir dir;
  const Mesh mesh = skinned_icosphere();
  write_gltf(dir.path(GetParam()), mesh);
  const Mesh back = read_gltf(dir.path(GetParam()));
  EXPECT_TRUE(test::same_geometry(mesh, back));
  ASSERT_TRUE(back.skin.has_value());
  EXPECT_EQ(back.skin->joint_names, mesh.skin->joint_names);
  EXPECT_EQ(back.skin->joint_parents, mesh.skin->joint_parents);
  for (int j = 0; j < 3; ++j) EXPECT_EQ(back.skin->inverse_bind_matrices[j], mesh.skin->inverse_bind_matrices[j]);
  ASSERT_EQ(back.skin->vertex_weights.cols(), 8);  // two JOINTS/WEIGHTS sets of four
  EXPECT_EQ(back.skin->vertex_weights.leftCols(5), mesh.skin->vertex_weights);
  EXPECT_EQ(back.skin->vertex_joints.leftCols(5), mesh.skin->vertex_joints);
  EXPECT_TRUE((back.skin->vertex_weights.rightCols(3).array() == 0.0f).all());
}

INSTANTIATE_TEST_SUITE_P(BinaryAndText, GltfRoundTrip, ::testing::Values("skinned.glb", "skinned.gltf"));

/// A body and its hair as two objects, bound to one skin.
Mesh body_and_hair() {
  Mesh hair = test::icosphere(0);
  hair.vertices = hair.vertices * 0.3f;
  hair.vertices.col(1).array() += 1.5f;
  Mesh mesh = test::merged_objects({{"body", test::with_arbitrary_floats(test::icosphere(1))}, {"hair", hair}});
  mesh.skin = test::chain_skin(mesh.vertex_count(), 2);
  mesh.skin->vertex_joints.bottomRows(hair.vertex_count()).setConstant(1);
  return mesh;
}

TEST_P(GltfRoundTrip, ASceneOfSeveralObjectsIsWrittenAsThemAndReadBackAsThem) {
  test::ScratchDir dir;
  const Mesh mesh = body_and_hair();
  write_gltf(dir.path(GetParam()), mesh);
  const Mesh back = read_gltf(dir.path(GetParam()));
  EXPECT_TRUE(test::same_geometry(mesh, back));
  ASSERT_EQ(back.objects.size(), 2u);
  for (std::size_t o = 0; o < 2; ++o) {
    EXPECT_EQ(back.objects[o].name, mesh.objects[o].name);
    EXPECT_EQ(back.objects[o].first_vertex, mesh.objects[o].first_vertex);
    EXPECT_EQ(back.objects[o].vertex_count, mesh.objects[o].vertex_count);
    EXPECT_EQ(back.objects[o].first_triangle, mesh.objects[o].first_triangle);
    EXPECT_EQ(back.objects[o].triangle_count, mesh.objects[o].triangle_count);
  }
  ASSERT_TRUE(back.skin.has_value());
  EXPECT_EQ(back.skin->vertex_joints.leftCols(1), mesh.skin->vertex_joints);
  // Viewers see two meshes, each its own node bound to the one skin.
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(dir.path(GetParam()).string(), 0);
  ASSERT_NE(scene, nullptr) << importer.GetErrorString();
  ASSERT_EQ(scene->mNumMeshes, 2u);
  EXPECT_EQ(scene->mMeshes[1]->mNumVertices, static_cast<unsigned>(mesh.objects[1].vertex_count));
  ASSERT_NE(scene->mRootNode->FindNode("hair"), nullptr);
  EXPECT_EQ(scene->mRootNode->FindNode("hair")->mNumMeshes, 1u);
  // A mesh of one object is written as one mesh, as before.
  write_gltf(dir.path("one.glb"), skinned_icosphere());
  EXPECT_TRUE(read_gltf(dir.path("one.glb")).objects.empty());
}

TEST(GltfIo, AssimpReadsOurSkinnedGlb) {
  test::ScratchDir dir;
  const Mesh mesh = skinned_icosphere();
  write_gltf(dir.path("skinned.glb"), mesh);
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(dir.path("skinned.glb").string(), 0);
  ASSERT_NE(scene, nullptr) << importer.GetErrorString();
  ASSERT_EQ(scene->mNumMeshes, 1u);
  const aiMesh& imported = *scene->mMeshes[0];
  EXPECT_EQ(imported.mNumVertices, static_cast<unsigned>(mesh.vertex_count()));
  EXPECT_EQ(imported.mNumFaces, static_cast<unsigned>(mesh.triangle_count()));
  ASSERT_EQ(imported.mNumBones, 3u);
  std::vector<double> weight_sum(imported.mNumVertices, 0.0);
  for (unsigned b = 0; b < imported.mNumBones; ++b) {
    for (unsigned w = 0; w < imported.mBones[b]->mNumWeights; ++w) {
      weight_sum[imported.mBones[b]->mWeights[w].mVertexId] += imported.mBones[b]->mWeights[w].mWeight;
    }
  }
  for (const double sum : weight_sum) EXPECT_NEAR(sum, 1.0, 1e-6);
  EXPECT_NE(scene->mRootNode->FindNode("spine"), nullptr);
}

TEST(GltfIo, TruncatedGlbIsParseError) {
  test::ScratchDir dir;
  write_gltf(dir.path("full.glb"), test::icosphere(1));
  std::string bytes = read_file_bytes(dir.path("full.glb"));
  bytes.resize(bytes.size() / 2);
  const std::string message = test::error_message<ParseError>([&] { read_gltf(dir.write("cut.glb", bytes)); });
  EXPECT_TRUE(test::starts_with(message, dir.path("cut.glb").string() + ": ")) << message;
}

// A declared count is checked before anything is allocated, and products of declared
// numbers cannot wrap round: 2^62 elements of 12 bytes is 0 modulo 2^64.
TEST(GltfIo, AnAccessorClaimingMoreThanItsBufferHoldsIsRefusedBeforeAnythingIsAllocated) {
  test::ScratchDir dir;
  const test::HandWrittenSkin skin;
  const std::string positions = R"("count": 4, "type": "VEC3")";
  const auto with_positions = [&](const std::string& replacement) {
    std::string json = skin.json();
    json.replace(json.find(positions), positions.size(), replacement);
    return json;
  };
  const auto wrapping = dir.write("wrapping.gltf", with_positions(R"("count": 4611686018427387904, "type": "VEC3")"));
  EXPECT_EQ(test::error_message<ParseError>([&] { read_gltf(wrapping); }), wrapping.string() + ": accessor 0 reads past the end of its buffer (truncated file?)");
  std::string no_data = with_positions(R"("count": 1000000000000, "type": "VEC3")");
  no_data.replace(no_data.find(R"("bufferView": 0, )"), std::strlen(R"("bufferView": 0, )"), "");
  const auto zeros = dir.write("zeros.gltf", no_data);
  EXPECT_NE(test::error_message<InvalidInputError>([&] { read_gltf(zeros); }).find("accessor 0 declares 1000000000000 elements without data"), std::string::npos);
}

TEST(GltfIo, NotJsonIsParseError) {
  test::ScratchDir dir;
  EXPECT_THROW(read_gltf(dir.write("junk.gltf", "{ not json")), ParseError);
}

}  // namespace
}  // namespace skinpose
