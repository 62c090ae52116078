#include "skinpose/util/gzip_file.h"

#include <zlib.h>

#include <fmt/format.h>

#include "skinpose/util/error.h"
#include "skinpose/util/read_file.h"

namespace skinpose {

std::string read_gzip_file(const std::filesystem::path& path) {
  require_readable_file(path);
  gzFile file = gzopen(path.string().c_str(), "rb");
  if (file == nullptr) throw IoError(fmt::format("{}: cannot open for reading", path.string()));
  std::string content;
  char buffer[1 << 16];
  while (true) {
    const int count = gzread(file, buffer, sizeof(buffer));
    if (count < 0) {
      int code = 0;
      const std::string reason = gzerror(file, &code);
      gzclose(file);
      throw ParseError(fmt::format("{}: corrupt gzip data ({})", path.string(), reason));
    }
    if (count == 0) break;
    content.append(buffer, static_cast<std::size_t>(count));
  }
  // gzread stops quietly at a truncated stream; gzclose reports it.
  const int closed = gzclose(file);
  if (closed != Z_OK) throw ParseError(fmt::format("{}: truncated or corrupt gzip data", path.string()));
  return content;
}

}  // namespace skinpose
