#include "skinpose/infer/pose_transfer.h"

#include <cmath>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "skinpose/infer/facing.h"
#include "skinpose/infer/network_mesh.h"
#include "skinpose/infer/rig_prediction.h"
#include "skinpose/infer/user_frame.h"
#include "skinpose/mesh/geometry.h"
#include "skinpose/util/error.h"
#include "support/test_meshes.h"
#include "support/tiny_forward_networks.h"

namespace skinpose {
namespace {

ForwardNetworks tiny_model(int network_vertices) { return *test::tiny_forward_networks(network_vertices, 3); }

/// An elongated sphere about a person's surface area, in meters (so its unit is told as such).
Mesh stretched_sphere(int subdivisions, float height) {
  Mesh mesh = test::icosphere(subdivisions);
  mesh.vertices.col(1) *= height;
  mesh.vertices *= static_cast<float>(std::sqrt(1.5 / surface_area(mesh)));
  return mesh;
}

void expect_valid_rig(const Rig& rig, int vertices) {
  ASSERT_EQ(rig.vertex_count(), vertices);
  EXPECT_EQ(rig.joint_count(), 24);
  EXPECT_NO_THROW(validate_rig(rig, "predicted"));
}

TEST(PoseTransfer, AtTheNetworkResolutionTheResultIsTheNetworkOutput) {
  ForwardNetworks model = tiny_model(1000);
  const Mesh source = stretched_sphere(3, 2.0f);  // 642 vertices: nothing to simplify
  const Mesh reference = stretched_sphere(3, 1.5f);  // 642: over half the resolution, so not subdivided
  PoseTransferOptions exact;
  exact.residual_smoothing = 0;  // the network's correction as it is
  exact.fit.iterations = 0;      // the networks alone: no test-time fit to replace their result
  const PoseTransferResult result = transfer_pose(model, source, reference, exact);
  ASSERT_EQ(result.posed.vertex_count(), source.vertex_count());
  EXPECT_EQ(result.posed.triangles, source.triangles);
  // With the correction smoothed (the default), the result moves off the raw output, by
  // less than the output moved the source.
  PoseTransferOptions smoothed;
  smoothed.fit.iterations = 0;
  const PoseTransferResult smooth = transfer_pose(model, source, reference, smoothed);
  EXPECT_GT((smooth.posed.vertices - result.posed.vertices).norm(), 0.0f);
  EXPECT_LT((smooth.posed.vertices - result.posed.vertices).norm(), (result.posed.vertices - source.vertices).norm());

  const NetworkMesh s = prepare_network_mesh(source, model.config(), "s");
  const NetworkMesh r = prepare_network_mesh(reference, model.config(), "r");
  ASSERT_EQ(s.vertex_count(), source.vertex_count());
  const NetworkRig source_rig = run_rigging_net(model, s), reference_rig = run_rigging_net(model, r);
  const Vertices direct = model.transfer_one(s.input, source_rig, r.input, reference_rig);
  for (int v = 0; v < source.vertex_count(); ++v) {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(result.posed.vertices(v, c), direct(v, c) + s.centre[c], 1e-5f);
  }
  expect_valid_rig(result.source_rig, source.vertex_count());
  expect_valid_rig(result.reference_rig, reference.vertex_count());
  EXPECT_FALSE(std::isfinite(result.fit_distance));  // no fit: the networks' result stands
}

// The result says whether the fit posed it: with every fit accepted its distance is there,
// with none accepted the networks' result stands and says so.
TEST(PoseTransfer, TheResultSaysWhetherTheFitExplainedTheReference) {
  ForwardNetworks model = tiny_model(1000);
  const Mesh source = stretched_sphere(3, 2.0f), reference = stretched_sphere(3, 1.5f);
  PoseTransferOptions options;
  options.fit.accept_distance = options.fit.abandon_distance = 10.0f;
  const PoseTransferResult fitted = transfer_pose(model, source, reference, options);
  EXPECT_TRUE(std::isfinite(fitted.fit_distance));
  EXPECT_LE(fitted.fit_distance, 10.0);
  options.fit.accept_distance = options.fit.abandon_distance = 0.0f;
  EXPECT_FALSE(std::isfinite(transfer_pose(model, source, reference, options).fit_distance));
}

TEST(PoseTransfer, AFinerSourceKeepsItsTopologyAndAgreesWhereVerticesWereKept) {
  ForwardNetworks model = tiny_model(300);
  const Mesh source = stretched_sphere(4, 2.0f);  // 2562 vertices → about 300
  const Mesh reference = stretched_sphere(3, 1.0f);
  const PoseTransferResult result = transfer_pose(model, source, reference);
  ASSERT_EQ(result.posed.vertex_count(), source.vertex_count());
  EXPECT_EQ(result.posed.triangles, source.triangles);
  EXPECT_TRUE(result.posed.vertices.allFinite());
  expect_valid_rig(result.source_rig, source.vertex_count());

  // The full-resolution rig is the network's skinning rig wherever a vertex was kept.
  const NetworkMesh s = prepare_network_mesh(source, model.config(), "s");
  EXPECT_LT(std::abs(s.vertex_count() - 300), 30);
  const Rig kept = network_resolution_rig(model.config(), s, skinning_rig(run_rigging_net(model, s), s, kDefaultWeightDiffusion));
  for (int k = 0; k < s.vertex_count(); k += 17) {
    const int v = s.simplified.kept_vertices[static_cast<std::size_t>(k)];
    EXPECT_EQ(result.source_rig.vertex_joints.row(v), kept.vertex_joints.row(k));
    EXPECT_TRUE(result.source_rig.vertex_weights.row(v).isApprox(kept.vertex_weights.row(k), 1e-6f));
  }
}

TEST(PoseTransfer, PredictRigMatchesTheTransfersSourceRig) {
  ForwardNetworks model = tiny_model(300);
  const Mesh source = stretched_sphere(4, 2.0f);
  const Rig rig = predict_rig(model, source, "s", {}, kDefaultWeightDiffusion);  // transfer skins with diffused weights
  const PoseTransferResult result = transfer_pose(model, source, stretched_sphere(2, 1.0f));
  EXPECT_EQ(rig.vertex_joints, result.source_rig.vertex_joints);
  EXPECT_TRUE(rig.joints.isApprox(result.source_rig.joints));
}

TEST(PoseTransfer, FileUnitsAndAxesDoNotChangeTheResult) {
  ForwardNetworks model = tiny_model(300);
  const Mesh source = stretched_sphere(4, 2.0f), reference = stretched_sphere(3, 1.2f);
  PoseTransferOptions options;
  options.residual_smoothing = 0;  // an untrained network's raw residual: the strictest comparison of the frames alone
  // No test-time fit: an untrained network's parts make its energy so flat that float
  // rounding between the two frames sends it to other minima (3 cm apart here).
  options.fit.iterations = 0;
  const PoseTransferResult meters = transfer_pose(model, source, reference, options);
  // The same source as a Z-up file in centimeters, placed elsewhere.
  CanonicalFrame file;
  file.rotation = rotation_to_y_up(Axis::positive_z);
  file.scale = 0.01f;
  file.center = Eigen::Vector3f(0.3f, -0.2f, 1.0f);
  Mesh source_file = source;
  source_file.vertices = from_canonical(file, (source.vertices.rowwise() - bounding_box(source.vertices).center().transpose()).eval());
  options.source_frame.up = Axis::positive_z;  // units told from the area
  const PoseTransferResult centimeters = transfer_pose(model, source_file, reference, options);
  const Vertices back = to_canonical(file, centimeters.posed.vertices);
  const Vertices expected = meters.posed.vertices.rowwise() - bounding_box(source.vertices).center().transpose();
  // Equal up to float rounding through the networks (under a millimetre on a 1.5 m² body).
  EXPECT_LT((back - expected).cwiseAbs().maxCoeff(), 1e-3f);
  EXPECT_EQ(centimeters.source_rig.vertex_joints, meters.source_rig.vertex_joints);
  // The rig's transforms act in the file's frame: they take the file's source to the result.
  const Vertices skinned = skin_vertices(source_file.vertices, centimeters.source_rig.vertex_joints, centimeters.source_rig.vertex_weights,
                                         centimeters.transforms);
  const Vertices skinned_meters = skin_vertices(source.vertices, meters.source_rig.vertex_joints, meters.source_rig.vertex_weights, meters.transforms);
  EXPECT_LT((to_canonical(file, skinned) - (skinned_meters.rowwise() - bounding_box(source.vertices).center().transpose())).cwiseAbs().maxCoeff(), 1e-3f);
}

TEST(PoseTransfer, SmallSeparatePartsMoveRigidly) {
  ForwardNetworks model = tiny_model(300);
  Mesh source = stretched_sphere(3, 2.0f);
  const Eigen::Index body_vertices = source.vertices.rows();
  // Two eyes: icospheres of 2 cm radius in front of the head, separate from the body.
  const float top = source.vertices.col(1).maxCoeff();
  for (const float side : {-0.04f, 0.04f}) {
    const Mesh eye = test::icosphere(1);
    const Eigen::Index base = source.vertices.rows(), first = source.triangles.rows();
    source.vertices.conservativeResize(base + eye.vertices.rows(), 3);
    source.vertices.bottomRows(eye.vertices.rows()) = (0.02f * eye.vertices).rowwise() + Eigen::RowVector3f(side, 0.8f * top, 0.25f);
    source.triangles.conservativeResize(first + eye.triangles.rows(), 3);
    source.triangles.bottomRows(eye.triangles.rows()) = eye.triangles.array() + static_cast<std::int32_t>(base);
  }
  const PoseTransferResult result = transfer_pose(model, source, stretched_sphere(3, 1.0f));
  ASSERT_EQ(result.posed.vertex_count(), source.vertex_count());
  const auto distances = [](const Vertices& v, Eigen::Index begin, Eigen::Index end) {
    std::vector<float> out;
    for (Eigen::Index a = begin; a < end; ++a) {
      for (Eigen::Index b = a + 1; b < end; ++b) out.push_back((v.row(a) - v.row(b)).norm());
    }
    return out;
  };
  const Eigen::Index eye_vertices = (source.vertices.rows() - body_vertices) / 2;
  for (int eye = 0; eye < 2; ++eye) {
    const Eigen::Index begin = body_vertices + eye * eye_vertices, end = begin + eye_vertices;
    const std::vector<float> before = distances(source.vertices, begin, end), after = distances(result.posed.vertices, begin, end);
    for (std::size_t k = 0; k < before.size(); ++k) EXPECT_NEAR(after[k], before[k], 1e-5f) << eye;
  }
}

TEST(PoseTransfer, SeamSplitCopiesOfAVertexMoveTogether) {
  ForwardNetworks model = tiny_model(300);
  Mesh source = stretched_sphere(4, 2.0f);
  // Split the mesh along a seam, as glTF exporters do at UV borders: the triangles in front
  // (z > 0) get their own copies of the vertices they use.
  const int original = source.vertex_count();
  std::vector<std::int32_t> copy_of(static_cast<std::size_t>(original), -1);
  std::vector<Eigen::RowVector3f> added;
  for (Eigen::Index f = 0; f < source.triangle_count(); ++f) {
    float z = 0;
    for (int c = 0; c < 3; ++c) z += source.vertices(source.triangles(f, c), 2);
    if (z <= 0) continue;
    for (int c = 0; c < 3; ++c) {
      std::int32_t& copy = copy_of[static_cast<std::size_t>(source.triangles(f, c))];
      if (copy < 0) copy = original + static_cast<std::int32_t>(added.size()), added.push_back(source.vertices.row(source.triangles(f, c)));
      source.triangles(f, c) = copy;
    }
  }
  source.vertices.conservativeResize(original + static_cast<Eigen::Index>(added.size()), 3);
  for (std::size_t i = 0; i < added.size(); ++i) source.vertices.row(original + static_cast<Eigen::Index>(i)) = added[i];
  ASSERT_GT(added.size(), 500u);

  const PoseTransferResult result = transfer_pose(model, source, stretched_sphere(3, 1.0f));
  ASSERT_EQ(result.posed.vertex_count(), source.vertex_count());
  EXPECT_EQ(result.posed.triangles, source.triangles);
  expect_valid_rig(result.source_rig, source.vertex_count());
  for (int v = 0; v < original; ++v) {
    const std::int32_t copy = copy_of[static_cast<std::size_t>(v)];
    if (copy < 0) continue;
    EXPECT_EQ(result.posed.vertices.row(copy), result.posed.vertices.row(v)) << v;
    EXPECT_EQ(result.source_rig.vertex_joints.row(copy), result.source_rig.vertex_joints.row(v)) << v;
  }
}

TEST(PoseTransfer, APointCloudIsRiggedAndPosedThroughItsXyzNeighbours) {
  ForwardNetworks model = tiny_model(300);
  Mesh cloud = stretched_sphere(4, 2.0f);
  cloud.triangles.resize(0, 3);
  const Rig rig = predict_rig(model, cloud, "cloud.ply");
  expect_valid_rig(rig, cloud.vertex_count());
  const PoseTransferResult result = transfer_pose(model, cloud, stretched_sphere(3, 1.0f));
  ASSERT_EQ(result.posed.vertex_count(), cloud.vertex_count());
  EXPECT_EQ(result.posed.triangle_count(), 0);
  EXPECT_TRUE(result.posed.vertices.allFinite());
  // The network sees about its resolution of the cloud's points.
  EXPECT_EQ(prepare_network_mesh(cloud, model.config(), "cloud").vertex_count(), 300);
}

TEST(PoseTransfer, SeveralComponentsAndNonManifoldEdgesArePosedTogether) {
  // A body with a separate "eye" (another closed component) and a fin of three triangles on
  // one edge (a non-manifold edge), as characters with eyes, hair cards and clothes have.
  ForwardNetworks model = tiny_model(300);
  Mesh body = stretched_sphere(4, 2.0f);
  Mesh eye = test::icosphere(1);
  eye.vertices *= 0.02f;
  eye.vertices.col(1).array() += body.vertices.col(1).maxCoeff() * 0.8f;
  const int base = body.vertex_count();
  Mesh both = body;
  both.vertices.conservativeResize(base + eye.vertex_count() + 1, 3);
  both.vertices.middleRows(base, eye.vertex_count()) = eye.vertices;
  both.vertices.row(base + eye.vertex_count()) = body.vertices.row(body.triangles(0, 0)) * 1.05f;  // the fin's tip
  both.triangles.conservativeResize(body.triangle_count() + eye.triangle_count() + 1, 3);
  both.triangles.middleRows(body.triangle_count(), eye.triangle_count()) = (eye.triangles.array() + base).matrix();
  both.triangles.row(body.triangle_count() + eye.triangle_count()) << body.triangles(0, 0), body.triangles(0, 1), base + eye.vertex_count();
  const PoseTransferResult result = transfer_pose(model, both, stretched_sphere(3, 1.0f));
  ASSERT_EQ(result.posed.vertex_count(), both.vertex_count());
  EXPECT_TRUE(result.posed.vertices.allFinite());
  expect_valid_rig(result.source_rig, both.vertex_count());
}

/// `count` unit boxes in a row, each its own 8 corners: a blocky low-poly figure.
Mesh boxes(int count) {
  Mesh mesh;
  mesh.vertices.resize(8 * count, 3);
  mesh.triangles.resize(12 * count, 3);
  const int faces[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4}, {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (int b = 0; b < count; ++b) {
    for (int c = 0; c < 8; ++c) mesh.vertices.row(8 * b + c) << 0.3f * static_cast<float>(c & 1), 0.3f * static_cast<float>((c >> 1) & 1) + 0.35f * static_cast<float>(b), 0.2f * static_cast<float>(c >> 2);
    for (int f = 0; f < 12; ++f) mesh.triangles.row(12 * b + f) << 8 * b + faces[f][0], 8 * b + faces[f][1], 8 * b + faces[f][2];
  }
  return mesh;
}

TEST(PoseTransfer, ALowPolyFigureIsSubdividedForTheNetworksAndKeepsItsVertices) {
  ForwardNetworks model = tiny_model(300);
  const Mesh figure = boxes(6);  // 48 corners: minetest's player has 56
  FrameOptions meters;
  meters.meters_per_unit = 1.0f;
  const PreparedMesh prepared = prepare_mesh(figure, meters, model.config(), "figure");
  ASSERT_GE(prepared.welded.mesh.vertex_count(), 150);  // half the network resolution
  const Vertices canonical = to_canonical(prepared.frame, figure.vertices);
  EXPECT_TRUE(prepared.welded.mesh.vertices.topRows(48).isApprox(canonical, 1e-6f));  // its own vertices first
  PoseTransferOptions options;
  options.source_frame = options.reference_frame = meters;
  const PoseTransferResult result = transfer_pose(model, figure, stretched_sphere(3, 1.5f), options);
  ASSERT_EQ(result.posed.vertex_count(), 48);
  EXPECT_EQ(result.posed.triangles, figure.triangles);
  EXPECT_TRUE(result.posed.vertices.allFinite());
  expect_valid_rig(result.source_rig, 48);
}

TEST(PoseTransfer, AnArmouredFiguresNetworksSeeItsShellsNotTheBoxesInsideOrItsCards) {
  ForwardNetworks model = tiny_model(300);
  // Six boxes (vertices 0-47), a shell over each (48-95), and 40 stacked quads beside them
  // (96-255, a wielded item as minetest draws one).
  const Mesh body = boxes(6);
  Mesh card;
  card.vertices.resize(4, 3);
  card.vertices << 0, 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1;
  card.triangles.resize(2, 3);
  card.triangles << 0, 1, 2, 0, 2, 3;
  std::vector<std::tuple<Mesh, float, Eigen::RowVector3f>> parts{{body, 1.0f, {0, 0, 0}}, {body, 1.1f, {-0.015f, -0.02f, -0.01f}}};
  for (int k = 0; k < 40; ++k) parts.emplace_back(card, 1.0f, Eigen::RowVector3f(0.6f + 0.002f * static_cast<float>(k), 0.5f, 0));
  Mesh figure = test::joined(parts);
  // The shells' rows spread a little (1.1x) from their boxes'; keep each over its own box.
  for (int b = 0; b < 6; ++b) figure.vertices.middleRows(48 + 8 * b, 8).col(1).array() -= 0.035f * static_cast<float>(b);
  FrameOptions meters;
  meters.meters_per_unit = 1.0f;
  const PreparedMesh prepared = prepare_mesh(figure, meters, model.config(), "figure");
  ASSERT_TRUE(prepared.welded.mesh.vertices.topRows(256).isApprox(to_canonical(prepared.frame, figure.vertices), 1e-6f));
  ASSERT_GT(prepared.network.vertex_count(), model.config().knn);
  for (const std::int32_t v : prepared.network.simplified.kept_vertices) EXPECT_TRUE(v >= 256 || (v >= 48 && v < 96)) << v;
  PoseTransferOptions options;
  options.source_frame = options.reference_frame = meters;
  const PoseTransferResult result = transfer_pose(model, figure, stretched_sphere(3, 1.5f), options);
  ASSERT_EQ(result.posed.vertex_count(), 256);
  EXPECT_TRUE(result.posed.vertices.allFinite());
  expect_valid_rig(result.source_rig, 256);
}

TEST(PoseTransfer, TheResultKeepsTheSourcesObjects) {
  ForwardNetworks model = tiny_model(300);
  Mesh figure = boxes(4);  // legs, trunk, head: objects of their own, as a game figure's file has them
  figure.objects = {{"legs", 0, 16, 0, 24}, {"trunk", 16, 8, 24, 12}, {"head", 24, 8, 36, 12}};
  PoseTransferOptions options;
  options.source_frame.meters_per_unit = options.reference_frame.meters_per_unit = 1.0f;
  const PoseTransferResult result = transfer_pose(model, figure, stretched_sphere(3, 1.5f), options);
  ASSERT_EQ(result.posed.objects.size(), 3u);
  for (std::size_t o = 0; o < 3; ++o) {
    EXPECT_EQ(result.posed.objects[o].name, figure.objects[o].name);
    EXPECT_EQ(result.posed.objects[o].first_vertex, figure.objects[o].first_vertex);
    EXPECT_EQ(result.posed.objects[o].triangle_count, figure.objects[o].triangle_count);
  }
  EXPECT_EQ(result.posed.triangles, figure.triangles);
}

TEST(PoseTransfer, TooSmallInputIsAnError) {
  ForwardNetworks model = tiny_model(300);
  Mesh tiny;  // one triangle: fewer points than the network's k neighbours
  tiny.vertices = (Vertices(3, 3) << 0, 0, 0, 1, 0, 0, 0, 1, 0).finished();
  tiny.triangles = (Triangles(1, 3) << 0, 1, 2).finished();
  try {
    predict_rig(model, tiny, "tiny.obj");
    FAIL() << "expected an error";
  } catch (const InvalidInputError& error) {
    EXPECT_NE(std::string(error.what()).find("tiny.obj"), std::string::npos);
  }
}

}  // namespace
}  // namespace skinpose
