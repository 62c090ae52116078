#pragma once
/// \file bvh.h
/// Biovision hierarchy files: the joint tree, its offsets, and the rotations of one frame or
/// of every frame. Position channels are read past: skinpose takes joint positions from the
/// body itself, and offsets only to tell a clip's bone directions (body/mocap_poses.h).

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace skinpose {

struct BvhJoint {
  std::string name;
  int parent = -1;                ///< index into BvhFrame::joints, -1 for a root
  Eigen::Vector3f offset = Eigen::Vector3f::Zero();  ///< from the parent, in the parent's frame
  Eigen::Matrix3f rotation;       ///< product of the rotation channels in their listed order
};

struct BvhFrame {
  std::vector<BvhJoint> joints;  ///< in file order: parents before children
  int frame_count = 0;
};

/// Parses `text`, taking the rotations of frame `frame`. ParseError "source:line: …" for
/// malformed files, a frame past the end, or too few values.
BvhFrame parse_bvh(std::string_view text, const std::string& source, int frame = 0);
BvhFrame read_bvh(const std::filesystem::path& path, int frame = 0);

/// Every frame of a clip: the joints (their `rotation` that of frame 0) and each frame's
/// rotations, [frame][joint]. The same errors as parse_bvh, for any frame.
struct BvhClip {
  std::vector<BvhJoint> joints;
  std::vector<std::vector<Eigen::Matrix3f>> rotations;
};
BvhClip parse_bvh_clip(std::string_view text, const std::string& source);
BvhClip read_bvh_clip(const std::filesystem::path& path);

}  // namespace skinpose
