#include "skinpose/rig/skeleton.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "skinpose/util/error.h"

namespace skinpose {
namespace {

TEST(Skeleton, TheHumanOneMatchesTheDesignTable) {
  const Skeleton& human = human_skeleton();
  EXPECT_EQ(human.family(), "human");
  ASSERT_EQ(human.joint_count(), 24);
  EXPECT_EQ(human.name(0), "pelvis");
  EXPECT_EQ(human.name(15), "head");
  EXPECT_EQ(human.name(23), "right_hand");
  EXPECT_EQ(human.parent(0), -1);
  EXPECT_EQ(human.parent(12), 9);   // neck → spine3
  EXPECT_EQ(human.parent(16), 13);  // left_shoulder → left_collar
  EXPECT_EQ(human.parent(23), 21);  // right_hand → right_wrist
  for (int j = 1; j < human.joint_count(); ++j) EXPECT_LT(human.parent(j), j);
}

TEST(Skeleton, MirrorPairsLeftAndRight) {
  const Skeleton& human = human_skeleton();
  EXPECT_EQ(human.mirrored(human.index("left_elbow")), human.index("right_elbow"));
  EXPECT_EQ(human.mirrored(human.index("right_foot")), human.index("left_foot"));
  EXPECT_EQ(human.mirrored(human.index("spine2")), human.index("spine2"));
  for (int j = 0; j < human.joint_count(); ++j) {
    EXPECT_EQ(human.mirrored(human.mirrored(j)), j);
    const int parent = human.parent(j);
    if (parent >= 0) EXPECT_EQ(human.parent(human.mirrored(j)), human.mirrored(parent));
  }
  EXPECT_THROW(human.index("tail"), InvalidInputError);
  EXPECT_FALSE(human.find("tail").has_value());
}

TEST(Skeleton, AnyTreeIsASkeletonAndALoneSideMirrorsToItself) {
  const Skeleton tripod("tripod", {"hub", "left_leg", "right_leg", "left_eye"}, {-1, 0, 0, 0});
  EXPECT_EQ(tripod.mirrored(1), 2);
  EXPECT_EQ(tripod.mirrored(3), 3);  // no right_eye
  EXPECT_EQ(skeleton_description(tripod), "tripod (4 joints)");
  const Skeleton back = skeleton_from_json(skeleton_to_json(tripod));
  EXPECT_EQ(back, tripod);
  EXPECT_FALSE(back == human_skeleton());
}

TEST(Skeleton, ABrokenTreeIsRefusedWithItsFamilyNamed) {
  const auto message = [](const auto& make) {
    try {
      make();
    } catch (const InvalidInputError& error) {
      return std::string(error.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message([] { Skeleton("cat", {"a", "b"}, {-1}); }).find("cat skeleton"), std::string::npos);
  EXPECT_NE(message([] { Skeleton("cat", {"a", "a"}, {-1, 0}); }).find("twice"), std::string::npos);
  EXPECT_NE(message([] { Skeleton("cat", {"a", "b"}, {-1, 1}); }).find("parents precede"), std::string::npos);
  EXPECT_NE(message([] { Skeleton("cat", {"a", "b"}, {-1, -1}); }).find("parents precede"), std::string::npos);  // two roots
  EXPECT_NE(message([] { Skeleton("cat", {}, {}); }).find("cat skeleton"), std::string::npos);
  EXPECT_THROW(skeleton_from_json(nlohmann::json{{"family", "cat"}}), InvalidInputError);
}

}  // namespace
}  // namespace skinpose
