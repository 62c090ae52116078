// Posing a body like itself returns it (issue 11): reference = source gives the source back
// within 3 mm RMS per metre of height, at 1k and at 13380 vertices, with the shipped model
// and transfer's defaults. Needs MakeHuman data (skips without it) and models/skinpose.pt.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "skinpose/data/pair_generator.h"
#include "skinpose/forward/forward_networks.h"
#include "skinpose/infer/pose_transfer.h"
#include "support/makehuman_suite.h"

namespace skinpose {
namespace {

double rms_per_metre(const Vertices& result, const Vertices& source) {
  const double height = source.col(1).maxCoeff() - source.col(1).minCoeff();
  return std::sqrt((result - source).rowwise().squaredNorm().mean()) / height;
}

TEST(SelfPairs, ReferenceEqualToTheSourceReturnsTheSource) {
  SKINPOSE_SKIP_WITHOUT_MAKEHUMAN();
  ASSERT_TRUE(std::filesystem::exists(SKINPOSE_DEFAULT_MODEL)) << "the shipped model is missing: " << SKINPOSE_DEFAULT_MODEL;
  const std::unique_ptr<ForwardNetworks> networks = open_forward_networks(SKINPOSE_DEFAULT_MODEL);
  ForwardNetworks& model = *networks;
  PoseTransferOptions options;
  options.source_frame.meters_per_unit = options.reference_frame.meters_per_unit = 1.0f;  // generated bodies are in meters
  for (const int vertices : {1000, 0}) {
    const PairGenerator generator(std::shared_ptr<const BodyModel>(open_body_model("makehuman:" + test::makehuman_directory().string(), vertices)));
    for (std::uint64_t index = 0; index < 2; ++index) {
      const TrainingPair pair = generator.generate(/*seed=*/20261218, index);  // never a training seed
      const PoseTransferResult result = transfer_pose(model, pair.source, pair.source, options);
      const double error = rms_per_metre(result.posed.vertices, pair.source.vertices);
      const Vertices a = result.posed.vertices.rowwise() - result.posed.vertices.colwise().mean();
      const Vertices b = pair.source.vertices.rowwise() - pair.source.vertices.colwise().mean();
      std::printf("%d vertices, pair %d: %.2f mm RMS per metre (%.2f centred)\n", pair.source.vertex_count(), static_cast<int>(index), 1000 * error,
                  1000 * rms_per_metre(a, b));
      EXPECT_LT(error, 0.003) << pair.source.vertex_count() << " vertices, pair " << index;
    }
  }
}

}  // namespace
}  // namespace skinpose
