#include "skinpose/body/artist_body.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "skinpose/body/smpl_body.h"
#include "skinpose/io/mesh_io.h"
#include "skinpose/mesh/geometry.h"
#include "skinpose/rig/skeleton.h"
#include "skinpose/util/error.h"
#include "skinpose/util/random.h"
#include "support/expect_error.h"
#include "support/synthetic_smpl.h"
#include "support/test_meshes.h"

namespace skinpose {
namespace {

class ArtistBodyTest : public ::testing::Test {
 protected:
  test::ScratchDir dir;
  std::shared_ptr<const BodyModel> base = std::make_shared<SmplBody>(test::write_synthetic_smpl(dir.path("smpl.npz")));
};

TEST_F(ArtistBodyTest, KeepsItsOwnWeightsAndTurnsItsLimbsToTheBaseRestPose) {
  const Mesh figure = test::skinned_ellipsoid_body();  // our own names, in meters, +Y up, facing +Z
  write_mesh(dir.path("figure.glb"), figure);
  const ArtistBody body(dir.path("figure.glb"), base);
  ASSERT_EQ(body.vertex_count(), figure.vertex_count());
  for (Eigen::Index v = 0; v < figure.vertices.rows(); ++v) {
    Eigen::Index slot = 0;
    body.vertex_weights().row(v).maxCoeff(&slot);
    ASSERT_EQ(body.vertex_joints()(v, slot), figure.skin->vertex_joints(v, 0)) << "vertex " << v;
  }
  // Its bones point as the base's at rest, at its own lengths (where a joint has one child:
  // one turn cannot align a pelvis's three bones at once); a drawn height is its height.
  Random random(1);
  const ShapedBody base_rest = base->shaped(base->sample_shape(random));
  const ShapedBody shaped = body.shaped({1.7f});
  EXPECT_NEAR(bounding_box(shaped.vertices).extent().y(), 1.7f, 1e-4f);
  const auto& parents = human_skeleton().joint_parents();
  for (int j = 1; j < human_skeleton().joint_count(); ++j) {
    const Eigen::Vector3f ours = shaped.joints.row(j) - shaped.joints.row(parents[static_cast<std::size_t>(j)]);
    const Eigen::Vector3f theirs = base_rest.joints.row(j) - base_rest.joints.row(parents[static_cast<std::size_t>(j)]);
    const int parent = parents[static_cast<std::size_t>(j)];
    if (std::count(parents.begin(), parents.end(), parent) > 1 || ours.norm() < 1e-6f || theirs.norm() < 1e-6f) continue;
    EXPECT_GT(ours.normalized().dot(theirs.normalized()), 0.9999f) << human_skeleton().name(j);
  }
  // The rest pose poses it as it is; its shape round-trips.
  EXPECT_TRUE(body.posed(shaped, Pose::rest(human_skeleton())).vertices.isApprox(shaped.vertices, 1e-6f));
  EXPECT_EQ(body.shape_from_json(body.shape_to_json({1.62f})), std::vector<float>{1.62f});
  Random draws(3);
  for (int i = 0; i < 20; ++i) {
    const float height = body.sample_shape(draws).at(0);
    EXPECT_GE(height, 1.5f);
    EXPECT_LE(height, 1.95f);
  }
}

TEST_F(ArtistBodyTest, AMeshWhoseSkeletonNamesNoPersonIsAnErrorNamingIt) {
  Mesh chain = test::skinned_ellipsoid_body();
  for (std::string& name : chain.skin->joint_names) name = "bone_" + name.substr(name.size() - 1) + std::to_string(name.size());
  write_mesh(dir.path("chain.glb"), chain);
  const std::string message = test::error_message<InvalidInputError>([&] { ArtistBody(dir.path("chain.glb"), base); });
  EXPECT_NE(message.find("chain.glb: its skeleton does not name a person"), std::string::npos) << message;
}

TEST_F(ArtistBodyTest, ItsMeshesAreTheFolderLessTheHeldOut) {
  for (const char* name : {"b.glb", "a.pmd", "m_tunic_short.pmd", "notes.txt", "more/c.gltf"}) dir.write(std::string("art/") + name, "x");
  const std::vector<std::filesystem::path> found = artist_meshes(dir.path("art"), {"m_tunic_short"});
  EXPECT_EQ(found, (std::vector<std::filesystem::path>{dir.path("art/a.pmd"), dir.path("art/b.glb"), dir.path("art/more/c.gltf")}));
  EXPECT_THROW(artist_meshes(dir.path("nowhere"), {}), InvalidInputError);
}

}  // namespace
}  // namespace skinpose
