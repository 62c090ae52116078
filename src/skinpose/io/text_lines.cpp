#include "skinpose/io/text_lines.h"

#include <charconv>
#include <cmath>

#include <fmt/format.h>

#include "skinpose/util/error.h"

namespace skinpose {

TextLines::TextLines(std::string_view text, std::string source)
    : text_(text), source_(std::move(source)) {}

bool TextLines::next() {
  if (position_ >= text_.size()) return false;
  std::size_t end = text_.find('\n', position_);
  const std::size_t next_position = end == std::string_view::npos ? text_.size() : end + 1;
  if (end == std::string_view::npos) end = text_.size();
  line_ = text_.substr(position_, end - position_);
  if (!line_.empty() && line_.back() == '\r') line_.remove_suffix(1);
  position_ = next_position;
  ++line_number_;
  return true;
}

void TextLines::fail(std::string_view message) const {
  throw ParseError(fmt::format("{}:{}: {}", source_, line_number_, message));
}

namespace {
bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }
}  // namespace

std::string_view Tokens::next() {
  std::size_t start = 0;
  while (start < rest_.size() && is_space(rest_[start])) ++start;
  std::size_t end = start;
  while (end < rest_.size() && !is_space(rest_[end])) ++end;
  const std::string_view token = rest_.substr(start, end - start);
  rest_.remove_prefix(end);
  return token;
}

bool Tokens::empty() {
  std::size_t start = 0;
  while (start < rest_.size() && is_space(rest_[start])) ++start;
  rest_.remove_prefix(start);
  return rest_.empty();
}

float parse_float(std::string_view token, const TextLines& where) {
  if (token.empty()) where.fail("expected a number, found the end of the line");
  // from_chars rejects a leading '+', which some exporters write.
  const std::string_view digits = token.front() == '+' ? token.substr(1) : token;
  float value = 0.0f;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (error == std::errc::result_out_of_range) {
    // Denormals come back as out of range; overflow becomes infinity, which validation names.
    value = std::strtof(std::string(digits).c_str(), nullptr);
  } else if (error != std::errc() || end != digits.data() + digits.size()) {
    where.fail(fmt::format("expected a number, found '{}'", token));
  }
  return value;
}

long long parse_integer(std::string_view token, const TextLines& where) {
  if (token.empty()) where.fail("expected an integer, found the end of the line");
  const std::string_view digits = token.front() == '+' ? token.substr(1) : token;
  long long value = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (error != std::errc() || end != digits.data() + digits.size()) {
    where.fail(fmt::format("expected an integer, found '{}'", token));
  }
  return value;
}

}  // namespace skinpose
