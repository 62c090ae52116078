#include "skinpose/io/zero_ad_skeleton.h"

#include <fmt/format.h>

#include "skinpose/util/error.h"
#include "skinpose/util/printable_text.h"

namespace skinpose {

namespace {

/// The bones of one `<standard_skeleton>` element's text, in document order.
BoneTree read_bones(const std::string& xml, std::size_t begin, std::size_t end, const std::string& source) {
  BoneTree tree;
  std::vector<int> open;  // the bones whose elements enclose the cursor
  std::size_t at = begin;
  while (true) {
    const std::size_t tag = xml.find('<', at);
    if (tag == std::string::npos || tag >= end) break;
    const std::size_t close = xml.find('>', tag);
    if (close == std::string::npos || close > end) throw ParseError(fmt::format("{}: a tag of the skeleton is not closed", source));
    const std::string_view element(xml.data() + tag + 1, close - tag - 1);
    at = close + 1;
    if (element.starts_with("/bone")) {
      if (open.empty()) throw ParseError(fmt::format("{}: a </bone> closes no bone", source));
      open.pop_back();
      continue;
    }
    if (!element.starts_with("bone")) continue;
    const std::size_t name = element.find("name=\"");
    const std::size_t name_end = name == std::string_view::npos ? name : element.find('"', name + 6);
    if (name_end == std::string_view::npos) throw ParseError(fmt::format("{}: a <bone> has no name", source));
    tree.names.emplace_back(element.substr(name + 6, name_end - name - 6));
    tree.parents.push_back(open.empty() ? -1 : open.back());
    if (!element.ends_with("/")) open.push_back(static_cast<int>(tree.names.size()) - 1);
  }
  if (!open.empty()) throw ParseError(fmt::format("{}: bone '{}' is not closed", source, printable_line(tree.names[static_cast<std::size_t>(open.back())])));
  return tree;
}

}  // namespace

std::optional<BoneTree> standard_skeleton(const std::string& xml, int bone_count, const std::string& source) {
  for (std::size_t at = xml.find("<standard_skeleton"); at != std::string::npos; at = xml.find("<standard_skeleton", at + 1)) {
    const std::size_t end = xml.find("</standard_skeleton>", at);
    if (end == std::string::npos) throw ParseError(fmt::format("{}: a <standard_skeleton> is not closed", source));
    const std::size_t opened = xml.find('>', at);
    if (opened > end) throw ParseError(fmt::format("{}: a <standard_skeleton> tag is not closed", source));
    BoneTree tree = read_bones(xml, opened + 1, end, source);
    if (static_cast<int>(tree.names.size()) == bone_count) return tree;
  }
  return std::nullopt;
}

std::filesystem::path pmd_skeleton_path(const std::filesystem::path& pmd) {
  std::filesystem::path path = pmd;
  return path.replace_extension(".skeleton.xml");
}

}  // namespace skinpose
