#include "skinpose/body/bvh.h"

#include <numbers>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "skinpose/io/text_lines.h"
#include "skinpose/util/error.h"
#include "skinpose/util/read_file.h"

namespace skinpose {

BvhFrame parse_bvh(std::string_view text, const std::string& source, int frame) {
  TextLines lines(text, source);
  BvhFrame result;
  std::vector<std::vector<std::string>> channels;  // per joint
  std::vector<int> stack;                          // open joints (-2 marks an End Site block)
  int pending = -1;                                // joint whose '{' comes next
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
      result.joints.push_back(std::move(joint));
      channels.emplace_back();
      pending = static_cast<int>(result.joints.size()) - 1;
    } else if (keyword == "End") {
      pending = -2;
    } else if (keyword == "{") {
      stack.push_back(pending);
      pending = -1;
    } else if (keyword == "}") {
      if (stack.empty()) lines.fail("unbalanced '}'");
      stack.pop_back();
    } else if (keyword == "CHANNELS") {
      if (stack.empty() || stack.back() < 0) lines.fail("CHANNELS outside a joint");
      const long long count = parse_integer(tokens.next(), lines);
      for (long long c = 0; c < count; ++c) {
        const std::string_view name = tokens.next();
        if (name.empty()) lines.fail("fewer channel names than the count");
        channels[stack.back()].emplace_back(name);
      }
    } else if (keyword == "MOTION") {
      break;
    }
  }
  if (result.joints.empty()) throw ParseError(fmt::format("{}: no joints (not a BVH file?)", source));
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
  if (frame < 0 || frame >= frames) throw ParseError(fmt::format("{}: frame {} requested, the file has {}", source, frame, frames));
  result.frame_count = frames;
  std::string_view values_line;
  for (int f = 0; f <= frame; ++f) {
    if (!lines.next()) throw ParseError(fmt::format("{}: truncated: frame {} of {} is missing", source, f, frames));
    values_line = lines.line();
  }
  Tokens values(values_line);
  for (std::size_t j = 0; j < result.joints.size(); ++j) {
    Eigen::Matrix3f rotation = Eigen::Matrix3f::Identity();
    for (const std::string& channel : channels[j]) {
      const std::string_view token = values.next();
      if (token.empty()) lines.fail("frame has fewer values than channels");
      const float degrees = parse_float(token, lines);
      const float radians = degrees * std::numbers::pi_v<float> / 180.0f;
      if (channel == "Xrotation") rotation = rotation * Eigen::AngleAxisf(radians, Eigen::Vector3f::UnitX()).toRotationMatrix();
      else if (channel == "Yrotation") rotation = rotation * Eigen::AngleAxisf(radians, Eigen::Vector3f::UnitY()).toRotationMatrix();
      else if (channel == "Zrotation") rotation = rotation * Eigen::AngleAxisf(radians, Eigen::Vector3f::UnitZ()).toRotationMatrix();
    }
    result.joints[j].rotation = rotation;
  }
  return result;
}

BvhFrame read_bvh(const std::filesystem::path& path, int frame) { return parse_bvh(read_file_bytes(path), path.string(), frame); }

}  // namespace skinpose
