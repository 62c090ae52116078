#pragma once
/// \file bvh.h
/// Biovision hierarchy files: the joint tree and the rotations of one frame. Offsets and
/// position channels are read past: skinpose takes joint positions from the body itself.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace skinpose {

struct BvhJoint {
  std::string name;
  int parent = -1;                ///< index into BvhFrame::joints, -1 for a root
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

}  // namespace skinpose
