#pragma once
/// \file error.h
/// The exception hierarchy of skinpose. The library throws these and never prints or
/// exits; the command line catches them at the top and prints `skinpose: error: <what()>`.
/// Every message is one line that names the file (or the argument) and the problem; bytes
/// a message quotes from a file are escaped so that it prints as one line (printable_text.h).

#include <stdexcept>
#include <string>

#include "skinpose/util/printable_text.h"

namespace skinpose {

/// Base of every error skinpose raises on purpose.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(printable_line(message)) {}
};

/// A file cannot be opened, read or written, or its extension names no known format.
class IoError : public Error {
 public:
  using Error::Error;
};

/// A file's content does not follow its format: malformed or truncated.
class ParseError : public Error {
 public:
  using Error::Error;
};

/// Well-formed input whose content skinpose cannot use: an empty mesh, NaN coordinates,
/// a face index out of range, too many vertices, a bad argument value.
class InvalidInputError : public Error {
 public:
  using Error::Error;
};

}  // namespace skinpose
