#include "skinpose/mesh/joint_names.h"

#include <cctype>

namespace skinpose {

std::vector<std::string> name_tokens(std::string_view name) {
  if (const auto colon = name.rfind(':'); colon != std::string_view::npos) name = name.substr(colon + 1);  // namespace prefix
  std::vector<std::string> tokens;
  std::string current;
  auto flush = [&] {
    if (!current.empty()) tokens.push_back(current);
    current.clear();
  };
  for (std::size_t i = 0; i < name.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(name[i]);
    if (!std::isalnum(c)) {
      flush();
      continue;
    }
    if (!current.empty()) {
      const unsigned char previous = static_cast<unsigned char>(name[i - 1]);
      const bool case_step = std::isupper(c) && std::islower(previous);                  // camelCase
      const bool digit_step = (std::isdigit(c) != 0) != (std::isdigit(previous) != 0);  // toe1
      if (case_step || digit_step) flush();
    }
    current.push_back(static_cast<char>(std::tolower(c)));
  }
  flush();
  return tokens;
}

JointSide side_of(const std::vector<std::string>& tokens) {
  for (const std::string& t : tokens) {
    if (t == "l" || t == "left") return JointSide::left;
    if (t == "r" || t == "right") return JointSide::right;
  }
  return JointSide::none;
}

}  // namespace skinpose
