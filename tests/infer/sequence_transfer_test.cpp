#include "skinpose/infer/sequence_transfer.h"

#include <filesystem>

#include <Eigen/Geometry>
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "skinpose/io/animation.h"
#include "skinpose/mesh/geometry.h"
#include "skinpose/nn/torch_networks.h"
#include "skinpose/util/error.h"
#include "support/test_meshes.h"
#include "support/tiny_forward_networks.h"

namespace skinpose {
namespace {

Mesh body(int subdivisions, float height, float lean) {
  Mesh mesh = test::icosphere(subdivisions);
  mesh.vertices.col(1) *= height;
  mesh.vertices *= static_cast<float>(std::sqrt(1.5 / surface_area(mesh)));
  mesh.vertices = mesh.vertices * Eigen::AngleAxisf(lean, Eigen::Vector3f::UnitZ()).toRotationMatrix().transpose();
  return mesh;
}

struct Sequence {
  std::unique_ptr<ForwardNetworks> model = test::tiny_forward_networks(300, 4);
  Mesh source = body(4, 2.0f, 0.0f);
  std::vector<Mesh> frames;
  std::vector<std::string> names;

  Sequence() {
    for (int t = 0; t < 7; ++t) {
      frames.push_back(body(3, 1.6f, 0.05f * static_cast<float>(t)));  // a slow lean
      names.push_back(fmt::format("frame{}", t));
    }
  }
};

TEST(SequenceTransfer, WithoutSmoothingEachFrameIsItsOwnTransferWhateverTheBatch) {
  Sequence s;
  SequenceOptions options;
  options.smoothing_frames = 0;
  options.batch = 3;  // batches of 3, 3 and 1
  options.show_progress = false;
  // A sequence rigs its source once, as read; a single transfer also reads it turned
  // (readings.h). Without readings the two are the same transfer.
  options.transfer.fit.also_turned = false;
  const SequenceResult result = transfer_sequence(*s.model, s.source, s.frames, s.names, options);
  ASSERT_EQ(result.frames.size(), 7u);
  EXPECT_EQ(result.raw_jitter_mm, result.jitter_mm);
  for (int t : {0, 4, 6}) {
    const PoseTransferResult single = transfer_pose(*s.model, s.source, s.frames[static_cast<std::size_t>(t)], options.transfer);
    EXPECT_EQ(result.frames[static_cast<std::size_t>(t)].triangles, s.source.triangles);
    EXPECT_LT((result.frames[static_cast<std::size_t>(t)].vertices - single.posed.vertices).cwiseAbs().maxCoeff(), 1e-4f) << t;
  }
}

TEST(SequenceTransfer, SmoothingLowersJitter) {
  Sequence s;
  SequenceOptions options;
  options.smoothing_frames = 1.5;
  options.show_progress = false;
  const SequenceResult result = transfer_sequence(*s.model, s.source, s.frames, s.names, options);
  ASSERT_EQ(result.frames.size(), 7u);
  EXPECT_GT(result.raw_jitter_mm, 0.0);
  EXPECT_LT(result.jitter_mm, result.raw_jitter_mm);
  for (const Mesh& frame : result.frames) EXPECT_TRUE(frame.vertices.allFinite());
}

TEST(SequenceTransfer, TornSkinIsMendedUnderSmoothingAsInASingleTransfer) {
  // assimp's BCN_Epileptic.X (BSD; assimp-testmodels, which scripts/setup.sh installs) posed
  // like a later frame of its own animation: the shipped model tears its hands there.
  const std::filesystem::path bcn = "/usr/share/assimp/models/X/BCN_Epileptic.X";
  if (!std::filesystem::exists(bcn)) GTEST_SKIP() << "assimp-testmodels not installed (apt-get install assimp-testmodels)";
  const AnimationFrames animation = sample_animation(bcn, 10, 0, 20);
  const Mesh& source = animation.frames.front();
  const std::vector<Mesh> still(3, animation.frames.back());  // a pose held: smoothing changes nothing
  const std::vector<std::string> names(3, "still");
  const std::unique_ptr<PoseNetworks> model = open_networks(SKINPOSE_DEFAULT_MODEL);
  PoseTransferOptions torn;
  torn.repair_tears = false;
  const PoseTransferResult mended = transfer_pose(*model, source, still.front());
  ASSERT_GT((transfer_pose(*model, source, still.front(), torn).posed.vertices - mended.posed.vertices).cwiseAbs().maxCoeff(), 1e-3f);
  SequenceOptions options;
  options.smoothing_frames = 1.5;
  options.show_progress = false;
  const SequenceResult result = transfer_sequence(*model, source, still, names, options);
  for (const Mesh& frame : result.frames) EXPECT_LT((frame.vertices - mended.posed.vertices).cwiseAbs().maxCoeff(), 1e-4f);
}

TEST(SequenceTransfer, SmoothingCanKeepAFittedFramesJointsJoined) {
  // BCN's own dance onto BCN at rest: the fit explains most frames, whose joints are joined.
  const std::filesystem::path bcn = "/usr/share/assimp/models/X/BCN_Epileptic.X";
  if (!std::filesystem::exists(bcn)) GTEST_SKIP() << "assimp-testmodels not installed (apt-get install assimp-testmodels)";
  const AnimationFrames animation = sample_animation(bcn, 10, 0, 8);
  const std::vector<std::string> names(animation.frames.size(), "frame");
  const std::unique_ptr<PoseNetworks> model = open_networks(SKINPOSE_DEFAULT_MODEL);
  SequenceOptions options;
  options.show_progress = false;
  // The largest joint gap of each frame, in meters of the file (BCN is in meters).
  const auto gaps = [&](const SequenceResult& result) {
    std::vector<float> out;
    for (const Transforms& frame : result.transforms) {
      float gap = 0;
      for (int j = 1; j < result.source_rig.joint_count(); ++j) {
        const Eigen::Vector4f joint = result.source_rig.joints.row(j).transpose().homogeneous();
        gap = std::max(gap, (frame[static_cast<std::size_t>(j)] * joint -
                             frame[static_cast<std::size_t>(result.source_rig.joint_parents[static_cast<std::size_t>(j)])] * joint).norm());
      }
      out.push_back(gap);
    }
    return out;
  };
  options.smoothing_frames = 0;
  const std::vector<float> raw = gaps(transfer_sequence(*model, animation.frames.front(), animation.frames, names, options));
  options.smoothing_frames = 1.0;
  const std::vector<float> loose = gaps(transfer_sequence(*model, animation.frames.front(), animation.frames, names, options));
  options.keep_joints_joined = true;
  const std::vector<float> joined = gaps(transfer_sequence(*model, animation.frames.front(), animation.frames, names, options));
  int fitted = 0, pulled_apart = 0;
  for (std::size_t t = 0; t < raw.size(); ++t) {
    if (raw[t] >= 1e-4f) continue;
    ++fitted;
    pulled_apart += loose[t] > 1e-3f;
    EXPECT_LT(joined[t], 1e-4f) << "frame " << t;
  }
  EXPECT_GE(fitted, 4);
  EXPECT_GE(pulled_apart, 1);  // smoothing joints where they are pulls some apart
}

TEST(SequenceTransfer, JitterOfAConstantVelocityIsZero) {
  std::vector<JointPositions> joints;
  for (int t = 0; t < 5; ++t) joints.push_back(JointPositions::Constant(3, 3, 0.01f * static_cast<float>(t)));
  EXPECT_NEAR(joint_jitter_mm(joints), 0.0, 1e-6);
  joints[2](0, 0) += 0.001f;  // one joint kicked by 1 mm at t = 2: second differences 1, 2, 1 mm over 9 terms
  EXPECT_NEAR(joint_jitter_mm(joints), 4.0 / 9.0, 1e-3);
}

TEST(SequenceTransfer, AnEmptySequenceIsAnError) {
  Sequence s;
  EXPECT_THROW(transfer_sequence(*s.model, s.source, {}, {}, SequenceOptions{}), InvalidInputError);
}

}  // namespace
}  // namespace skinpose
