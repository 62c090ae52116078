#pragma once
/// \file text_lines.h
/// Line-by-line reading of the text mesh formats (OBJ, OFF, ascii PLY), with errors that
/// say `file:line: problem`.

#include <string>
#include <string_view>

namespace skinpose {

/// Walks the lines of a text, tracking the line number for error messages.
class TextLines {
 public:
  /// `source` is the file name that prefixes every error.
  TextLines(std::string_view text, std::string source);

  /// Moves to the next line (without its "\n" or "\r\n"); false when the text is exhausted.
  bool next();
  std::string_view line() const { return line_; }
  int line_number() const { return line_number_; }
  /// The not yet consumed text after the current line.
  std::string_view rest() const { return text_.substr(position_); }
  /// Byte offset just past the current line.
  std::size_t position() const { return position_; }

  /// Throws ParseError "source:line: message".
  [[noreturn]] void fail(std::string_view message) const;
  const std::string& source() const { return source_; }

 private:
  std::string_view text_;
  std::string source_;
  std::string_view line_;
  std::size_t position_ = 0;
  int line_number_ = 0;
};

/// Splits a line into whitespace-separated tokens.
class Tokens {
 public:
  explicit Tokens(std::string_view line) : rest_(line) {}
  /// The next token, or an empty view when none is left.
  std::string_view next();
  bool empty();

 private:
  std::string_view rest_;
};

/// Strict number parsing: the whole token must be a number, else `where.fail(...)`.
float parse_float(std::string_view token, const TextLines& where);
long long parse_integer(std::string_view token, const TextLines& where);

}  // namespace skinpose
