#include "skinpose/body/bvh.h"

#include <numbers>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "skinpose/io/text_lines.h"
#include "skinpose/util/error.h"
#include "skinpose/util/read_file.h"

namespace skinpose {

namespace {

/// The hierarchy and the MOTION header, read up to the first frame's line.
struct BvhHeader {
  std::vector<BvhJoint> joints;
  std::vector<std::vector<std::string>> channels;  // per joint
  int frames = 0;
};

BvhHeader parse_header(TextLines& lines, const std::string& source) {
  BvhHeader header;
  std::vector<int> stack;  // open joints (-2 marks an End Site block)
  int pending = -1;        // joint whose '{' comes next
  bool in_hierarchy = false;
  while (lines.next()) {
    Tokens tokens(lines.line());
    const std::string_view keyword = tokens.next();
    if (keyword.empty()) continue;
    if (keyword == "HIERARCHY") {
      in_hierarchy = true;
    } else if (keyword == "ROOT" || keyword == "JOINT") {
      if (!in_hierarchy) lines.fail("joint before HIERARCHY");
      BvhJoint joint;
      joint.name = std::string(tokens.next());
      if (joint.name.empty()) lines.fail("joint without a name");
      joint.parent = stack.empty() ? -1 : stack.back();
      if (joint.parent == -2) lines.fail("joint inside an End Site");
      header.joints.push_back(std::move(joint));
      header.channels.emplace_back();
      pending = static_cast<int>(header.joints.size()) - 1;
    } else if (keyword == "End") {
      pending = -2;
    } else if (keyword == "{") {
      stack.push_back(pending);
      pending = -1;
    } else if (keyword == "}") {
      if (stack.empty()) lines.fail("unbalanced '}'");
      stack.pop_back();
    } else if (keyword == "OFFSET") {
      if (stack.empty() || stack.back() < 0) continue;  // an End Site's offset says nothing of a joint
      Eigen::Vector3f& offset = header.joints[static_cast<std::size_t>(stack.back())].offset;
      for (int axis = 0; axis < 3; ++axis) {
        const std::string_view value = tokens.next();
        if (value.empty()) lines.fail("OFFSET with fewer than three values");
        offset[axis] = parse_float(value, lines);
      }
    } else if (keyword == "CHANNELS") {
      if (stack.empty() || stack.back() < 0) lines.fail("CHANNELS outside a joint");
      const long long count = parse_integer(tokens.next(), lines);
      for (long long c = 0; c < count; ++c) {
        const std::string_view name = tokens.next();
        if (name.empty()) lines.fail("fewer channel names than the count");
        header.channels[stack.back()].emplace_back(name);
      }
    } else if (keyword == "MOTION") {
      break;
    }
  }
  if (header.joints.empty()) throw ParseError(fmt::format("{}: no joints (not a BVH file?)", source));
  if (!stack.empty()) throw ParseError(fmt::format("{}: truncated hierarchy (unclosed '{{')", source));
  // "Frames: N", "Frame Time: t", then one line of values per frame.
  int frames = -1;
  while (lines.next()) {
    Tokens tokens(lines.line());
    const std::string_view first = tokens.next();
    if (first == "Frames:") {
      frames = static_cast<int>(parse_integer(tokens.next(), lines));
    } else if (first == "Frame") {
      break;
    }
  }
  if (frames < 1) throw ParseError(fmt::format("{}: no frames in MOTION", source));
  header.frames = frames;
  return header;
}

/// The rotations of the frame on `line`, one per joint.
std::vector<Eigen::Matrix3f> parse_rotations(std::string_view line, const BvhHeader& header, TextLines& lines) {
  Tokens values(line);
  std::vector<Eigen::Matrix3f> rotations(header.joints.size(), Eigen::Matrix3f::Identity());
  for (std::size_t j = 0; j < header.joints.size(); ++j) {
    Eigen::Matrix3f& rotation = rotations[j];
    for (const std::string& channel : header.channels[j]) {
      const std::string_view token = values.next();
      if (token.empty()) lines.fail("frame has fewer values than channels");
      const float degrees = parse_float(token, lines);
      const float radians = degrees * std::numbers::pi_v<float> / 180.0f;
      if (channel == "Xrotation") rotation = rotation * Eigen::AngleAxisf(radians, Eigen::Vector3f::UnitX()).toRotationMatrix();
      else if (channel == "Yrotation") rotation = rotation * Eigen::AngleAxisf(radians, Eigen::Vector3f::UnitY()).toRotationMatrix();
      else if (channel == "Zrotation") rotation = rotation * Eigen::AngleAxisf(radians, Eigen::Vector3f::UnitZ()).toRotationMatrix();
    }
  }
  return rotations;
}

std::string_view frame_line(TextLines& lines, const std::string& source, int frame, int frames) {
  if (!lines.next()) throw ParseError(fmt::format("{}: truncated: frame {} of {} is missing", source, frame, frames));
  return lines.line();
}

}  // namespace

BvhFrame parse_bvh(std::string_view text, const std::string& source, int frame) {
  TextLines lines(text, source);
  BvhHeader header = parse_header(lines, source);
  if (frame < 0 || frame >= header.frames) throw ParseError(fmt::format("{}: frame {} requested, the file has {}", source, frame, header.frames));
  std::string_view values_line;
  for (int f = 0; f <= frame; ++f) values_line = frame_line(lines, source, f, header.frames);
  const std::vector<Eigen::Matrix3f> rotations = parse_rotations(values_line, header, lines);
  BvhFrame result;
  result.joints = std::move(header.joints);
  result.frame_count = header.frames;
  for (std::size_t j = 0; j < result.joints.size(); ++j) result.joints[j].rotation = rotations[j];
  return result;
}

BvhClip parse_bvh_clip(std::string_view text, const std::string& source) {
  TextLines lines(text, source);
  BvhHeader header = parse_header(lines, source);
  BvhClip clip;
  clip.rotations.reserve(static_cast<std::size_t>(header.frames));
  for (int f = 0; f < header.frames; ++f) clip.rotations.push_back(parse_rotations(frame_line(lines, source, f, header.frames), header, lines));
  clip.joints = std::move(header.joints);
  for (std::size_t j = 0; j < clip.joints.size(); ++j) clip.joints[j].rotation = clip.rotations.front()[j];
  return clip;
}

BvhFrame read_bvh(const std::filesystem::path& path, int frame) { return parse_bvh(read_file_bytes(path), path.string(), frame); }

BvhClip read_bvh_clip(const std::filesystem::path& path) { return parse_bvh_clip(read_file_bytes(path), path.string()); }

}  // namespace skinpose
