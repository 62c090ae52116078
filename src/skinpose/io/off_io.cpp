#include "skinpose/io/off_io.h"

#include <vector>

#include <fmt/format.h>

#include "skinpose/io/text_lines.h"
#include "skinpose/mesh/triangulate.h"
#include "skinpose/mesh/validate.h"
#include "skinpose/util/atomic_file.h"
#include "skinpose/util/error.h"
#include "skinpose/util/read_file.h"

namespace skinpose {

namespace {

/// The next line with content, comments (#…) stripped; false at the end of the text.
bool next_content_line(TextLines& lines, Tokens& tokens) {
  while (lines.next()) {
    std::string_view line = lines.line();
    line = line.substr(0, line.find('#'));
    tokens = Tokens(line);
    if (!tokens.empty()) return true;
  }
  return false;
}

}  // namespace

Mesh parse_off(std::string_view text, const std::string& source) {
  TextLines lines(text, source);
  Tokens tokens{std::string_view()};
  if (!next_content_line(lines, tokens)) throw ParseError(fmt::format("{}: empty file", source));
  const std::string_view keyword = tokens.next();
  if (keyword.size() < 3 || keyword.substr(keyword.size() - 3) != "OFF") {
    throw ParseError(fmt::format("{}: not an OFF file (header is '{}')", source, keyword));
  }
  // The counts may follow the keyword on the same line.
  if (tokens.empty() && !next_content_line(lines, tokens)) {
    throw ParseError(fmt::format("{}: truncated: no vertex and face counts", source));
  }
  const long long vertex_count = parse_integer(tokens.next(), lines);
  const long long face_count = parse_integer(tokens.next(), lines);
  if (vertex_count < 0 || face_count < 0) lines.fail("negative vertex or face count");
  check_vertex_count(vertex_count, source);

  std::vector<float> positions;
  positions.reserve(static_cast<std::size_t>(vertex_count) * 3);
  for (long long v = 0; v < vertex_count; ++v) {
    if (!next_content_line(lines, tokens)) {
      throw ParseError(fmt::format("{}: truncated: expected {} vertices, found {}", source, vertex_count, v));
    }
    for (int c = 0; c < 3; ++c) positions.push_back(parse_float(tokens.next(), lines));
  }
  std::vector<std::int32_t> triangles;
  std::vector<std::int32_t> polygon;
  for (long long f = 0; f < face_count; ++f) {
    if (!next_content_line(lines, tokens)) {
      throw ParseError(fmt::format("{}: truncated: expected {} faces, found {}", source, face_count, f));
    }
    const long long corners = parse_integer(tokens.next(), lines);
    if (corners < 3) lines.fail(fmt::format("face has {} corners, expected at least 3", corners));
    polygon.clear();
    for (long long c = 0; c < corners; ++c) {
      const long long index = parse_integer(tokens.next(), lines);
      if (index < 0 || index >= vertex_count) {
        throw InvalidInputError(fmt::format("{}:{}: face {} references vertex {}, but the file has {} vertices",
                                            source, lines.line_number(), f, index, vertex_count));
      }
      polygon.push_back(static_cast<std::int32_t>(index));
    }
    append_triangle_fan(polygon, triangles);
  }
  Mesh mesh;
  mesh.vertices = Eigen::Map<const Vertices>(positions.data(), static_cast<Eigen::Index>(vertex_count), 3);
  mesh.triangles = to_triangles(triangles);
  validate_mesh(mesh, source);
  return mesh;
}

Mesh read_off(const std::filesystem::path& path) {
  return parse_off(read_file_bytes(path), path.string());
}

void write_off(const std::filesystem::path& path, const Mesh& mesh) {
  std::string out = fmt::format("OFF\n{} {} 0\n", mesh.vertex_count(), mesh.triangle_count());
  for (int v = 0; v < mesh.vertex_count(); ++v) {
    fmt::format_to(std::back_inserter(out), "{} {} {}\n", mesh.vertices(v, 0), mesh.vertices(v, 1), mesh.vertices(v, 2));
  }
  for (int f = 0; f < mesh.triangle_count(); ++f) {
    fmt::format_to(std::back_inserter(out), "3 {} {} {}\n", mesh.triangles(f, 0), mesh.triangles(f, 1), mesh.triangles(f, 2));
  }
  write_file_atomically(path, [&](std::ostream& stream) {
    stream.write(out.data(), static_cast<std::streamsize>(out.size()));
  });
}

}  // namespace skinpose
