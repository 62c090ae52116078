#include "skinpose/body/bvh.h"

#include <numbers>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "skinpose/util/error.h"

namespace skinpose {
namespace {

constexpr const char* kTwoJoints = R"(HIERARCHY
ROOT hips
{
	OFFSET 0 0 0
	CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
	JOINT knee
	{
		OFFSET 0 -1 0
		CHANNELS 3 Xrotation Yrotation Zrotation
		End Site
		{
			OFFSET 0 -1 0
		}
	}
}
MOTION
Frames: 2
Frame Time: 0.04
1 2 3 90 0 0 0 0 0
0 0 0 0 0 0 30 0 45
)";

TEST(Bvh, ReadsHierarchyAndComposesChannelsInOrder) {
  const BvhFrame first = parse_bvh(kTwoJoints, "a.bvh", 0);
  ASSERT_EQ(first.joints.size(), 2u);
  EXPECT_EQ(first.frame_count, 2);
  EXPECT_EQ(first.joints[1].name, "knee");
  EXPECT_EQ(first.joints[1].parent, 0);
  EXPECT_TRUE((first.joints[0].rotation * Eigen::Vector3f::UnitX()).isApprox(Eigen::Vector3f::UnitY(), 1e-6f));  // 90° about Z
  const BvhFrame second = parse_bvh(kTwoJoints, "a.bvh", 1);
  const float d = std::numbers::pi_v<float> / 180.0f;
  const Eigen::Matrix3f expected = (Eigen::AngleAxisf(30 * d, Eigen::Vector3f::UnitX()) * Eigen::AngleAxisf(45 * d, Eigen::Vector3f::UnitZ())).toRotationMatrix();
  EXPECT_TRUE(second.joints[1].rotation.isApprox(expected, 1e-6f));  // "X Y Z" gives Rx·Ry·Rz
}

TEST(Bvh, ClipHoldsEveryFrameAndTheOffsets) {
  const BvhClip clip = parse_bvh_clip(kTwoJoints, "a.bvh");
  ASSERT_EQ(clip.rotations.size(), 2u);
  ASSERT_EQ(clip.joints.size(), 2u);
  EXPECT_TRUE(clip.joints[1].offset.isApprox(Eigen::Vector3f(0, -1, 0)));  // the End Site's offset is not the joint's
  for (int f = 0; f < 2; ++f) {
    const BvhFrame frame = parse_bvh(kTwoJoints, "a.bvh", f);
    for (std::size_t j = 0; j < 2; ++j) EXPECT_TRUE(clip.rotations[static_cast<std::size_t>(f)][j].isApprox(frame.joints[j].rotation));
  }
  std::string short_frame = kTwoJoints;
  short_frame.replace(short_frame.find("0 0 0 0 0 0 30 0 45"), 19, "0 0 0");
  EXPECT_THROW(parse_bvh_clip(short_frame, "b.bvh"), ParseError);  // the last frame is read too
  std::string bad_offset = kTwoJoints;
  bad_offset.replace(bad_offset.find("OFFSET 0 -1 0"), 13, "OFFSET 0 x 0");
  EXPECT_THROW(parse_bvh_clip(bad_offset, "c.bvh"), ParseError);
}

TEST(Bvh, MalformedFilesAreParseErrors) {
  EXPECT_THROW(parse_bvh(kTwoJoints, "a.bvh", 2), ParseError);
  std::string short_frame = kTwoJoints;
  short_frame.replace(short_frame.find("1 2 3 90 0 0 0 0 0"), 18, "1 2 3");
  EXPECT_THROW(parse_bvh(short_frame, "b.bvh"), ParseError);
  EXPECT_THROW(parse_bvh("HIERARCHY\nROOT a\n{\n", "c.bvh"), ParseError);
  EXPECT_THROW(parse_bvh("nothing", "d.bvh"), ParseError);
}

}  // namespace
}  // namespace skinpose
