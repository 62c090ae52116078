#include "skinpose/body/makehuman_rig_files.h"

#include <string>

#include <gtest/gtest.h>

#include "skinpose/util/error.h"
#include "support/expect_error.h"
#include "support/test_meshes.h"

namespace skinpose {
namespace {

constexpr const char* kSkeleton = R"({"bones":{
 "root":{"parent":null,"head":"ground","tail":"spine","rotation_plane":"p"},
 "spine":{"parent":"root","head":"spine","tail":"head","rotation_plane":"p"}},
 "joints":{"ground":[0,1],"spine":[2,3],"head":[4]},
 "planes":{"p":["ground","spine","head"]}})";

TEST(MakeHumanRigFiles, ReadsBonesJointsAndWeights) {
  test::ScratchDir dir;
  const MakeHumanSkeleton skeleton = read_makehuman_skeleton(dir.write("s.mhskel", kSkeleton), 5);
  ASSERT_EQ(skeleton.bones.size(), 2u);
  EXPECT_EQ(skeleton.bones[skeleton.bone_index.at("spine")].parent, "root");
  EXPECT_EQ(skeleton.bones[skeleton.bone_index.at("root")].parent, "");
  EXPECT_EQ(skeleton.bones[0].plane[2], "head");
  EXPECT_EQ(skeleton.joints.at("spine"), (std::vector<std::int32_t>{2, 3}));
  const MakeHumanWeights weights = read_makehuman_weights(dir.write("w.mhw", R"({"weights":{"spine":[[4,0.75],[3,1]]}})"), skeleton, 5);
  ASSERT_EQ(weights.at("spine").size(), 2u);
  EXPECT_EQ(weights.at("spine")[0], (std::pair<std::int32_t, float>{4, 0.75f}));
}

TEST(MakeHumanRigFiles, BadIndicesNamesAndNumbersAreOneLineErrorsNamingTheFile) {
  test::ScratchDir dir;
  const auto skeleton_error = [&](std::string text) {
    const auto path = dir.write("bad.mhskel", text);
    try {
      read_makehuman_skeleton(path, 5);
    } catch (const Error& error) {
      const std::string message = error.what();
      EXPECT_TRUE(test::starts_with(message, path.string() + ": ")) << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
      return message;
    }
    ADD_FAILURE() << "accepted " << text;
    return std::string();
  };
  std::string text = kSkeleton;
  const auto with = [&](const std::string& from, const std::string& to) {
    std::string changed = text;
    changed.replace(changed.find(from), from.size(), to);
    return changed;
  };
  EXPECT_NE(skeleton_error(with("[4]", "[5]")).find("joint 'head' uses vertex 5 of a mesh of 5"), std::string::npos);
  EXPECT_NE(skeleton_error(with("[4]", "[2.5]")).find("uses vertex 2.5"), std::string::npos);
  EXPECT_NE(skeleton_error(with("[4]", "[1e999]")).find("not valid JSON"), std::string::npos);
  EXPECT_NE(skeleton_error(with("\"tail\":\"head\"", "\"tail\":\"hat\"")).find("bone 'spine' uses undefined joint 'hat'"), std::string::npos);
  EXPECT_NE(skeleton_error(with("\"parent\":\"root\"", "\"parent\":\"pelvis\"")).find("undefined parent 'pelvis'"), std::string::npos);
  EXPECT_NE(skeleton_error(with("[4]", "4")).find("joint 'head' is not a list"), std::string::npos);
  EXPECT_NE(skeleton_error(with("\"bones\"", "\"bonez\"")).find("malformed skeleton"), std::string::npos);

  const MakeHumanSkeleton skeleton = read_makehuman_skeleton(dir.write("s.mhskel", kSkeleton), 5);
  const auto weights_error = [&](const std::string& pairs) {
    const auto path = dir.write("bad.mhw", R"({"weights":{"spine":)" + pairs + "}}");
    return test::error_message<Error>([&] { read_makehuman_weights(path, skeleton, 5); });
  };
  EXPECT_NE(weights_error("[[5,1]]").find("bone 'spine' uses vertex 5"), std::string::npos);
  // Past float's range: refused before the cast (it would be undefined).
  EXPECT_NE(weights_error("[[1,1e300]]").find("bone 'spine' has weight 1e+300 for vertex 1"), std::string::npos);
  EXPECT_NE(weights_error("[[1,-0.5]]").find("has weight -0.5"), std::string::npos);
  EXPECT_NE(weights_error("[[1,\"heavy\"]]").find("has weight \"heavy\""), std::string::npos);
  EXPECT_NE(weights_error("[[1]]").find("malformed weights"), std::string::npos);
  EXPECT_NE(weights_error("7").find("weights of bone 'spine' are not a list"), std::string::npos);
  const auto unknown = dir.write("unknown.mhw", R"({"weights":{"tail":[[1,1]]}})");
  EXPECT_NE(test::error_message<ParseError>([&] { read_makehuman_weights(unknown, skeleton, 5); }).find("weights for unknown bone 'tail'"), std::string::npos);
}

}  // namespace
}  // namespace skinpose
