#pragma once
/// \file atomic_file.h
/// Writing files so that a reader never sees a half-written one: the content goes to a
/// temporary file beside the destination, which is renamed over it only once complete.

#include <filesystem>
#include <functional>
#include <ostream>

namespace skinpose {

/// Calls `write` with a binary stream on a temporary file next to `path`, then renames the
/// temporary file to `path`. If `write` throws or the stream fails, the temporary file is
/// removed, `path` is left as it was, and the error propagates (IoError for stream failures).
void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& write);

}  // namespace skinpose
