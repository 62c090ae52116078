// The real-character benchmark on characters nobody here made, read where Debian puts them
// (scripts/setup.sh installs both packages; the test skips without them): assimp's
// BCN_Epileptic.X (BSD) and minetest's player (CC BY-SA 3.0), each posed by its own
// animation, with the shipped models/skinpose.pt.
#include "skinpose/eval/real_characters.h"

#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "skinpose/util/error.h"
#include "support/expect_error.h"

namespace skinpose {
namespace {

const std::filesystem::path kBcn = "/usr/share/assimp/models/X/BCN_Epileptic.X";
const std::filesystem::path kPlayer = "/usr/share/games/minetest/games/minetest_game/mods/player_api/models/character.b3d";

RealPairScore pair(double identity, double model) {
  RealPairScore score;
  score.identity_rms = identity;
  score.model_rms = {model};
  return score;
}

TEST(RealCharacters, RatiosAreSquaredRmsRatiosAndTheirGeometricMean) {
  RealCharacterReport report;
  report.characters = {"a"};
  report.models = {"m"};
  report.pairs = {pair(10, 5), pair(10, 20), pair(4, 4)};  // PMD / identity: 1/4, 4, 1
  report.self_rms = {{3.0}};
  EXPECT_DOUBLE_EQ(report.ratio(0, 0), 0.25);
  EXPECT_DOUBLE_EQ(report.ratio(1, 0), 4.0);
  EXPECT_NEAR(report.geometric_mean_ratio(0), 1.0, 1e-12);
  EXPECT_EQ(report.pairs_beating_identity(0), 1);  // a tie does not beat identity
  EXPECT_DOUBLE_EQ(report.mean_self_rms(0), 3.0);
}

TEST(RealCharacters, TheShippedModelPosesBothCharactersBetterThanLeavingThem) {
  if (!std::filesystem::exists(kBcn) || !std::filesystem::exists(kPlayer)) {
    GTEST_SKIP() << "assimp-testmodels or minetest-data not installed (apt-get install assimp-testmodels minetest-data)";
  }
  RealCharacterOptions options;
  options.characters = {kBcn, kPlayer};
  options.models = {SKINPOSE_DEFAULT_MODEL};
  options.pairs_per_character = 4;
  options.show_progress = false;
  const RealCharacterReport report = evaluate_real_characters(options);
  ASSERT_EQ(report.pairs.size(), 8u);
  ASSERT_EQ(report.pair_meshes.size(), 2u);
  EXPECT_EQ(report.pair_meshes[0].size(), 16u);  // source, reference, result, truth per pair
  for (const RealPairScore& score : report.pairs) {
    EXPECT_GE(score.identity_rms, 1000 * options.min_change);
    ASSERT_EQ(score.model_parts.size(), 1u);
    EXPECT_GE(score.model_parts[0].parts, 1);
  }
  // Measured: every BCN pair beats identity by 30x and more, the player's by 2x and more.
  EXPECT_LT(report.geometric_mean_ratio(0), 0.5);
  EXPECT_GE(report.pairs_beating_identity(0), 6);
  // A character posed like itself is left nearly as it is (the fit's start from rest).
  for (const double self : report.self_rms[0]) EXPECT_LT(self, 5.0);  // mm per metre of height
  EXPECT_NE(format_real_report(report).find("all 2 characters"), std::string::npos);
  EXPECT_EQ(real_report_json(report)["pairs"].size(), 8u);

  // A character's pairs are its own: scored alone, the player meets the same frames.
  options.characters = {kPlayer};
  const RealCharacterReport alone = evaluate_real_characters(options);
  ASSERT_EQ(alone.pairs.size(), 4u);
  for (std::size_t p = 0; p < 4; ++p) EXPECT_DOUBLE_EQ(alone.pairs[p].identity_rms, report.pairs[4 + p].identity_rms);
}

TEST(RealCharacters, AFileWithoutAnAnimationIsAOneLineError) {
  if (!std::filesystem::exists("/usr/share/assimp/models/BLEND/HUMAN.blend")) GTEST_SKIP() << "assimp-testmodels not installed";
  RealCharacterOptions options;
  options.characters = {"/usr/share/assimp/models/BLEND/HUMAN.blend"};
  options.models = {SKINPOSE_DEFAULT_MODEL};
  options.show_progress = false;
  const std::string message = test::error_message<InvalidInputError>([&] { evaluate_real_characters(options); });
  EXPECT_NE(message.find("HUMAN.blend: has no animation"), std::string::npos) << message;
}

}  // namespace
}  // namespace skinpose
