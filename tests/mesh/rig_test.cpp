#include "skinpose/mesh/rig.h"

#include <gtest/gtest.h>

#include "skinpose/util/error.h"
#include "support/expect_error.h"
#include "support/test_meshes.h"

namespace skinpose {
namespace {

Rig three_joint_rig() {
  Rig rig;
  rig.joint_names = {"root", "mid", "tip"};
  rig.joint_parents = {-1, 0, 1};
  rig.joints = (JointPositions(3, 3) << 0, 0, 0, 0.123456789f, 1, 0, 0, 2, 1e-7f).finished();
  rig.vertex_joints = (JointIndices(2, 2) << 0, 1, 2, 1).finished();
  rig.vertex_weights = (JointWeights(2, 2) << 0.3f, 0.7f, 0.9f, 0.1f).finished();
  return rig;
}

TEST(Rig, JsonRoundTripIsExact) {
  test::ScratchDir dir;
  const Rig rig = three_joint_rig();
  write_rig(dir.path("a.rig.json"), rig);
  const Rig back = read_rig(dir.path("a.rig.json"));
  EXPECT_EQ(back.joint_names, rig.joint_names);
  EXPECT_EQ(back.joint_parents, rig.joint_parents);
  EXPECT_EQ(back.joints, rig.joints);
  EXPECT_EQ(back.vertex_joints, rig.vertex_joints);
  EXPECT_EQ(back.vertex_weights, rig.vertex_weights);
  EXPECT_EQ(dominant_joints(back), (std::vector<int>{1, 2}));
}

TEST(Rig, JsonOfTheWrongShapeIsAParseErrorNeverTheJsonLibrarys) {
  // Inputs fuzzing found escaping as nlohmann's exceptions (docs/reliability.md).
  test::ScratchDir dir;
  EXPECT_THROW(read_rig(dir.write("overflow.json", "{\"format\": 9999E9999999999999999999999999999999}")), ParseError);
  EXPECT_THROW(read_rig(dir.write("array.json", "{\"format\": [1, 2], \"version\": {}}")), ParseError);
  EXPECT_THROW(read_rig(dir.write("list.json", "[1, 2, 3]")), ParseError);
  // A joint index or parent no int holds (fuzz/corpus/rig_json/regression-crash-0405…): cast, it was undefined behaviour.
  const std::string rig = R"({"format":"skinpose-rig","version":1,"joint_names":["root","tip"],"joint_parents":[-1,0],"joints":[[0,0,0],[0,1,0]],)"
                          R"("vertex_joints":[[JOINT,1]],"vertex_weights":[[0.25,0.75]]})";
  for (const std::string joint : {"19000000139052983700", "4294967296", "1e300"}) {
    std::string text = rig;
    text.replace(text.find("JOINT"), 5, joint);
    const auto path = dir.write("huge.json", text);
    EXPECT_TRUE(test::starts_with(test::error_message<ParseError>([&] { read_rig(path); }), path.string() + ": malformed rig")) << joint;
  }
}

TEST(Rig, ValidationNamesTheProblem) {
  Rig rig = three_joint_rig();
  rig.vertex_weights(1, 1) = 0.2f;
  EXPECT_TRUE(test::starts_with(test::error_message<InvalidInputError>([&] { validate_rig(rig, "r.json"); }), "r.json: weights of vertex 1 sum to 1.1, expected 1"));
  rig = three_joint_rig();
  rig.joint_parents = {-1, 2, 1};
  EXPECT_THROW(validate_rig(rig, "r.json"), InvalidInputError);
  test::ScratchDir dir;
  EXPECT_THROW(read_rig(dir.write("x.json", "{\"format\": \"skinpose-rig\", \"version\": 99}")), InvalidInputError);
  EXPECT_THROW(read_rig(dir.write("y.json", "[1, 2")), ParseError);
}

}  // namespace
}  // namespace skinpose
