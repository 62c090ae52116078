#include "skinpose/util/printable_text.h"

#include <cstdint>

namespace skinpose {

namespace {

/// The length of the well-formed UTF-8 sequence of a printable character at `text[at]`, or
/// 0 where the byte there must be escaped.
std::size_t printable_length(std::string_view text, std::size_t at) {
  const auto byte = [&](std::size_t i) { return static_cast<std::uint8_t>(text[i]); };
  const std::uint8_t lead = byte(at);
  if (lead < 0x80) return lead >= 0x20 && lead != 0x7f ? 1 : 0;
  std::size_t length = 0;
  std::uint32_t code = 0, smallest = 0;
  if ((lead & 0xe0) == 0xc0) length = 2, code = lead & 0x1f, smallest = 0x80;
  else if ((lead & 0xf0) == 0xe0) length = 3, code = lead & 0x0f, smallest = 0x800;
  else if ((lead & 0xf8) == 0xf0) length = 4, code = lead & 0x07, smallest = 0x10000;
  else return 0;
  if (at + length > text.size()) return 0;
  for (std::size_t i = 1; i < length; ++i) {
    if ((byte(at + i) & 0xc0) != 0x80) return 0;
    code = (code << 6) | (byte(at + i) & 0x3f);
  }
  // Overlong forms, surrogates, past U+10FFFF, and the C1 controls are not printable text.
  if (code < smallest || (code >= 0xd800 && code <= 0xdfff) || code > 0x10ffff || (code >= 0x80 && code < 0xa0)) return 0;
  return length;
}

}  // namespace

std::string printable_line(std::string_view text) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  out.reserve(text.size());
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t length = printable_length(text, at);
    if (length > 0) {
      out.append(text.substr(at, length));
      at += length;
      continue;
    }
    const auto byte = static_cast<std::uint8_t>(text[at++]);
    out += "\\x";
    out += kHex[byte >> 4];
    out += kHex[byte & 0xf];
  }
  return out;
}

bool is_printable_line(std::string_view text) {
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t length = printable_length(text, at);
    if (length == 0) return false;
    at += length;
  }
  return true;
}

}  // namespace skinpose
