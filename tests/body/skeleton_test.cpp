#include "skinpose/body/skeleton.h"

#include <gtest/gtest.h>

#include "skinpose/util/error.h"

namespace skinpose {
namespace {

TEST(Skeleton, MatchesDesignTable) {
  EXPECT_EQ(skeleton_joint_names()[0], "pelvis");
  EXPECT_EQ(skeleton_joint_names()[15], "head");
  EXPECT_EQ(skeleton_joint_names()[23], "right_hand");
  EXPECT_EQ(skeleton_joint_parents()[0], -1);
  EXPECT_EQ(skeleton_joint_parents()[12], 9);   // neck → spine3
  EXPECT_EQ(skeleton_joint_parents()[16], 13);  // left_shoulder → left_collar
  EXPECT_EQ(skeleton_joint_parents()[23], 21);  // right_hand → right_wrist
  for (int j = 1; j < kJointCount; ++j) EXPECT_LT(skeleton_joint_parents()[j], j);
}

TEST(Skeleton, MirrorPairsLeftAndRight) {
  EXPECT_EQ(mirrored_joint(skeleton_joint_index("left_elbow")), skeleton_joint_index("right_elbow"));
  EXPECT_EQ(mirrored_joint(skeleton_joint_index("right_foot")), skeleton_joint_index("left_foot"));
  EXPECT_EQ(mirrored_joint(skeleton_joint_index("spine2")), skeleton_joint_index("spine2"));
  for (int j = 0; j < kJointCount; ++j) {
    EXPECT_EQ(mirrored_joint(mirrored_joint(j)), j);
    const int parent = skeleton_joint_parents()[j];
    if (parent >= 0) {
      EXPECT_EQ(skeleton_joint_parents()[mirrored_joint(j)], mirrored_joint(parent));
    }
  }
  EXPECT_THROW(skeleton_joint_index("tail"), InvalidInputError);
}

}  // namespace
}  // namespace skinpose
