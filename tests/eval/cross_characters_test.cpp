// The cross-character benchmark on characters nobody here made (scripts/setup.sh installs
// both packages; the test skips without them): assimp's BCN_Epileptic.X and minetest's player,
// with the shipped models/skinpose.pt.
#include "skinpose/eval/cross_characters.h"

#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "skinpose/util/error.h"
#include "support/expect_error.h"
#include "support/test_meshes.h"

namespace skinpose {
namespace {

const std::filesystem::path kBcn = "/usr/share/assimp/models/X/BCN_Epileptic.X";
const std::filesystem::path kPlayer = "/usr/share/games/minetest/games/minetest_game/mods/player_api/models/character.b3d";

bool have_characters() { return std::filesystem::exists(kBcn) && std::filesystem::exists(kPlayer); }

CrossCharacterOptions options_for(std::vector<std::filesystem::path> characters) {
  CrossCharacterOptions options;
  options.characters = std::move(characters);
  options.models = {SKINPOSE_DEFAULT_MODEL};
  options.frames_per_reference = 2;
  options.show_progress = false;
  return options;
}

TEST(CrossCharacters, EachCharacterIsPosedLikeTheOthersFramesAndScoredLimbByLimb) {
  if (!have_characters()) GTEST_SKIP() << "assimp-testmodels or minetest-data not installed (apt-get install assimp-testmodels minetest-data)";
  CrossCharacterOptions options = options_for({kBcn, kPlayer});
  options.keep_meshes = true;
  const CrossCharacterReport report = evaluate_cross_characters(options);
  ASSERT_EQ(report.pairs.size(), 4u);  // each of two as source, two frames of the other
  ASSERT_EQ(report.pair_meshes.size(), 4u);
  // The player's skin gives whole arms and legs, a trunk and a head: six limbs to compare.
  EXPECT_EQ(report.character_limbs[1].size(), 6u);
  EXPECT_EQ(report.character_limbs[0].size(), 10u);
  for (const CrossPairScore& pair : report.pairs) {
    EXPECT_NE(pair.source, pair.reference);
    EXPECT_EQ(pair.limbs, 6);
    EXPECT_GT(pair.identity_degrees, 1.0);  // the frames are away from the source's rest
    ASSERT_EQ(pair.model_degrees.size(), 1u);
    EXPECT_TRUE(std::isfinite(pair.model_degrees[0]));
    EXPECT_EQ(report.pair_meshes[&pair - report.pairs.data()][2].vertex_count(), report.pair_meshes[&pair - report.pairs.data()][0].vertex_count());
  }
  EXPECT_EQ(report.worst_pairs(10).size(), 4u);
  EXPECT_NE(format_cross_report(report).find("BCN_Epileptic.X              source"), std::string::npos) << format_cross_report(report);
  EXPECT_NE(format_cross_report(report).find("worse than identity on average: "), std::string::npos);
  EXPECT_EQ(cross_report_json(report)["pairs"].size(), 4u);
}

TEST(CrossCharacters, ACharacterPosedLikeItsOwnAnimationMatchesItsLimbs) {
  if (!have_characters()) GTEST_SKIP() << "assimp-testmodels not installed (apt-get install assimp-testmodels)";
  // The same file twice: the truth is then the reference itself, so the limbs must agree
  // far better than the source at rest does (the frames, limbs and axes line up).
  test::ScratchDir dir;
  std::filesystem::create_symlink(kBcn, dir.path("twin.X"));
  const CrossCharacterReport report = evaluate_cross_characters(options_for({kBcn, dir.path("twin.X")}));
  ASSERT_EQ(report.pairs.size(), 4u);
  EXPECT_LT(report.mean_degrees(0), 0.5 * report.mean_degrees(1)) << format_cross_report(report);
}

TEST(CrossCharacters, OneCharacterOrOneWithoutASkinIsAOneLineError) {
  EXPECT_EQ(test::error_message<InvalidInputError>([] { evaluate_cross_characters(options_for({kBcn})); }),
            "eval --cross: give at least two characters, each posed like the others");
}

}  // namespace
}  // namespace skinpose
