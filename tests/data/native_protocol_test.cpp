// The native test protocol on the real MakeHuman data (skipped with a message when absent).
#include <algorithm>

#include <gtest/gtest.h>

#include "skinpose/body/makehuman_body.h"
#include "skinpose/data/pair_generator.h"
#include "support/makehuman_suite.h"

namespace skinpose {
namespace {

TEST(NativeProtocol, PairsAreNotOurLbsAndUseAnotherVertexSubset) {
  SKINPOSE_SKIP_WITHOUT_MAKEHUMAN();
  const std::string spec = "makehuman:" + test::makehuman_directory().string();
  const std::shared_ptr<const BodyModel> own = open_body_model(spec, 1000);
  const std::shared_ptr<const BodyModel> other = open_body_model(spec, 1000, /*subset_seed=*/77);
  const auto& own_subset = dynamic_cast<const MakeHumanBody&>(*own).body_vertices();
  const auto& other_subset = dynamic_cast<const MakeHumanBody&>(*other).body_vertices();
  EXPECT_NEAR(static_cast<double>(other_subset.size()), 1000.0, 40.0);
  std::vector<std::int32_t> shared;
  std::set_intersection(own_subset.begin(), own_subset.end(), other_subset.begin(), other_subset.end(), std::back_inserter(shared));
  EXPECT_LT(shared.size(), own_subset.size() * 8 / 10);  // most vertices differ

  const PairGenerator generator(other, native_protocol_options());
  for (std::uint64_t index = 0; index < 3; ++index) {
    const TrainingPair pair = generator.generate(5, index);
    ASSERT_TRUE(pair.native);
    // Posing the same 24-joint pose with our LBS lands elsewhere: the truth is not our skinning.
    PosedBody lbs = other->posed(other->shaped(pair.source_parameters.shape), pair.reference_parameters.pose);
    Vertices target(lbs.vertices.rows(), 3);
    for (std::size_t i = 0; i < pair.source_order.size(); ++i) target.row(static_cast<Eigen::Index>(i)) = lbs.vertices.row(pair.source_order[i]);
    const auto centred = [](const Vertices& v) { return Vertices(v.rowwise() - v.colwise().mean()); };
    const double differs = (centred(target) - centred(pair.target.vertices)).rowwise().norm().mean();
    EXPECT_GT(differs, 0.01) << "pair " << index;  // per-bone turns of up to 10° move the skin by centimetres
  }
}

}  // namespace
}  // namespace skinpose
