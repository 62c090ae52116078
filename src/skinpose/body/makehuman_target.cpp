#include "skinpose/body/makehuman_target.h"

#include <fmt/format.h>

#include "skinpose/io/text_lines.h"
#include "skinpose/util/error.h"
#include "skinpose/util/gzip_file.h"

namespace skinpose {

MorphTarget parse_morph_target(std::string_view text, int vertex_count, const std::string& source) {
  MorphTarget target;
  TextLines lines(text, source);
  while (lines.next()) {
    Tokens tokens(lines.line());
    const std::string_view first = tokens.next();
    if (first.empty() || first.front() == '#') continue;
    const long long index = parse_integer(first, lines);
    if (index < 0 || index >= vertex_count) {
      throw InvalidInputError(fmt::format("{}:{}: vertex index {} out of range (mesh has {})", source, lines.line_number(), index, vertex_count));
    }
    Eigen::Vector3f delta;
    for (int c = 0; c < 3; ++c) delta[c] = parse_float(tokens.next(), lines);
    target.indices.push_back(static_cast<std::int32_t>(index));
    target.deltas.push_back(delta);
  }
  return target;
}

MorphTarget read_morph_target(const std::filesystem::path& path, int vertex_count) {
  return parse_morph_target(read_gzip_file(path), vertex_count, path.string());
}

}  // namespace skinpose
