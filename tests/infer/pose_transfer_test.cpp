#include "skinpose/infer/pose_transfer.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include "skinpose/infer/network_mesh.h"
#include "skinpose/infer/rig_prediction.h"
#include "skinpose/util/error.h"
#include "support/test_meshes.h"
#include "support/tiny_network.h"

namespace skinpose {
namespace {

SkinposeModel tiny_model(int network_vertices) {
  torch::manual_seed(3);
  NetworkConfig config = test::tiny_network();
  config.network_vertices = network_vertices;
  SkinposeModel model(config);
  model->eval();
  return model;
}

Mesh stretched_sphere(int subdivisions, float height) {
  Mesh mesh = test::icosphere(subdivisions);
  mesh.vertices.col(1) *= height;
  return mesh;
}

void expect_valid_rig(const Rig& rig, int vertices) {
  ASSERT_EQ(rig.vertex_count(), vertices);
  EXPECT_EQ(rig.joint_count(), 24);
  EXPECT_NO_THROW(validate_rig(rig, "predicted"));
}

TEST(PoseTransfer, AtTheNetworkResolutionTheResultIsTheNetworkOutput) {
  SkinposeModel model = tiny_model(1000);
  const Mesh source = stretched_sphere(3, 2.0f);  // 642 vertices: nothing to simplify
  const Mesh reference = stretched_sphere(2, 1.5f);
  const PoseTransferResult result = transfer_pose(model, source, reference);
  ASSERT_EQ(result.posed.vertex_count(), source.vertex_count());
  EXPECT_EQ(result.posed.triangles, source.triangles);

  const NetworkMesh s = prepare_network_mesh(source, model->config(), "s");
  const NetworkMesh r = prepare_network_mesh(reference, model->config(), "r");
  ASSERT_EQ(s.vertex_count(), source.vertex_count());
  const NetworkRig source_rig = run_rigging_net(model, s), reference_rig = run_rigging_net(model, r);
  const torch::NoGradGuard no_grad;
  const torch::Tensor direct = model->transfer->forward({s.vertices, s.rings, source_rig.weights, source_rig.joints, r.vertices, r.rings,
                                                         reference_rig.weights, reference_rig.joints, s.knn, r.knn})[0];
  for (int v = 0; v < source.vertex_count(); ++v) {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(result.posed.vertices(v, c), direct[v][c].item<float>() + s.centre[c], 1e-5f);
  }
  expect_valid_rig(result.source_rig, source.vertex_count());
  expect_valid_rig(result.reference_rig, reference.vertex_count());
}

TEST(PoseTransfer, AFinerSourceKeepsItsTopologyAndAgreesWhereVerticesWereKept) {
  SkinposeModel model = tiny_model(300);
  const Mesh source = stretched_sphere(4, 2.0f);  // 2562 vertices → about 300
  const Mesh reference = stretched_sphere(3, 1.0f);
  const PoseTransferResult result = transfer_pose(model, source, reference);
  ASSERT_EQ(result.posed.vertex_count(), source.vertex_count());
  EXPECT_EQ(result.posed.triangles, source.triangles);
  EXPECT_TRUE(result.posed.vertices.allFinite());
  expect_valid_rig(result.source_rig, source.vertex_count());

  // The full-resolution rig is the network's rig wherever a vertex was kept.
  const NetworkMesh s = prepare_network_mesh(source, model->config(), "s");
  EXPECT_LT(std::abs(s.vertex_count() - 300), 30);
  const Rig kept = network_resolution_rig(model->config(), s, run_rigging_net(model, s));
  for (int k = 0; k < s.vertex_count(); k += 17) {
    const int v = s.simplified.kept_vertices[static_cast<std::size_t>(k)];
    EXPECT_EQ(result.source_rig.vertex_joints.row(v), kept.vertex_joints.row(k));
    EXPECT_TRUE(result.source_rig.vertex_weights.row(v).isApprox(kept.vertex_weights.row(k), 1e-6f));
  }
}

TEST(PoseTransfer, PredictRigMatchesTheTransfersSourceRig) {
  SkinposeModel model = tiny_model(300);
  const Mesh source = stretched_sphere(4, 2.0f);
  const Rig rig = predict_rig(model, source, "s");
  const PoseTransferResult result = transfer_pose(model, source, stretched_sphere(2, 1.0f));
  EXPECT_EQ(rig.vertex_joints, result.source_rig.vertex_joints);
  EXPECT_TRUE(rig.joints.isApprox(result.source_rig.joints));
}

TEST(PoseTransfer, TooSmallOrPointCloudInputIsAnError) {
  SkinposeModel model = tiny_model(300);
  Mesh tiny;  // one triangle: fewer points than the network's k neighbours
  tiny.vertices = (Vertices(3, 3) << 0, 0, 0, 1, 0, 0, 0, 1, 0).finished();
  tiny.triangles = (Triangles(1, 3) << 0, 1, 2).finished();
  EXPECT_THROW(predict_rig(model, tiny, "cube.obj"), InvalidInputError);
  Mesh cloud = test::icosphere(2);
  cloud.triangles.resize(0, 3);
  try {
    predict_rig(model, cloud, "cloud.ply");
    FAIL() << "expected an error";
  } catch (const InvalidInputError& error) {
    EXPECT_NE(std::string(error.what()).find("cloud.ply"), std::string::npos);
  }
}

}  // namespace
}  // namespace skinpose
