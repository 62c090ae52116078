#pragma once
/// \file expect_error.h
/// Checking that a call throws a given skinpose error, and reading its message.

#include <string>

#include <gtest/gtest.h>

namespace skinpose::test {

/// Runs `call`; returns the message of the ErrorType it throws. Records a test failure (and
/// returns "") when it throws nothing; any other exception type escapes and fails the test.
template <typename ErrorType, typename Call>
std::string error_message(Call&& call) {
  try {
    call();
  } catch (const ErrorType& error) {
    return error.what();
  }
  ADD_FAILURE() << "expected an exception, none was thrown";
  return "";
}

/// True when `text` starts with `prefix` (error messages start with the file name).
inline bool starts_with(const std::string& text, const std::string& prefix) { return text.rfind(prefix, 0) == 0; }

}  // namespace skinpose::test
