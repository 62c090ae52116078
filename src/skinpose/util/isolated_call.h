#pragma once
/// \file isolated_call.h
/// Runs a function in a child process under memory and time limits, for readers of
/// libraries we do not own (assimp has known crashes and runaway allocations on malformed
/// files): whatever happens inside, the caller gets the result or a one-line error. The
/// function returns its result as bytes (byte_stream.h); a skinpose Error it throws comes
/// back as the same type with the same message.

#include <cstddef>
#include <functional>
#include <string>

namespace skinpose {

struct IsolationLimits {
  /// Memory the child may map beyond what it inherits (RLIMIT_AS).
  std::size_t memory_bytes = std::size_t{4} << 30;
  /// Wall-clock seconds before the child is killed.
  double seconds = 120;
};

/// The limits for file readers: the defaults, or the environment's SKINPOSE_READER_MEMORY_MB
/// and SKINPOSE_READER_SECONDS. Throws InvalidInputError on a value that is not a positive number.
IsolationLimits reader_limits();

/// `work()` run in a forked child, its bytes returned. Throws what `work` threw (skinpose's
/// own errors keep their type; any other exception is a ParseError), or a ParseError
/// "SOURCE: WHAT crashed (…)", "… needed more than N MB", "… took longer than N s".
/// `source` names the file, `what` the reader ("assimp").
std::string isolated_call(const std::function<std::string()>& work, const IsolationLimits& limits, const std::string& source, const std::string& what);

}  // namespace skinpose
