#include "skinpose/io/obj_io.h"

#include <vector>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "skinpose/io/text_lines.h"
#include "skinpose/mesh/triangulate.h"
#include "skinpose/mesh/validate.h"
#include "skinpose/util/atomic_file.h"
#include "skinpose/util/read_file.h"

namespace skinpose {

namespace {

/// OBJ indices are 1-based, or negative relative to the current end of the list.
std::int32_t resolve_index(std::string_view token, long long count, const char* what,
                           const TextLines& lines) {
  const long long index = parse_integer(token, lines);
  const long long resolved = index > 0 ? index - 1 : count + index;
  if (index == 0 || resolved < 0 || resolved >= count) {
    lines.fail(fmt::format("{} index {} out of range ({} defined so far)", what, index, count));
  }
  return static_cast<std::int32_t>(resolved);
}

/// The `o` objects with their counts, where they tile the mesh as Mesh::objects asks (each
/// object's faces on its own vertices); otherwise none, the file's objects sharing vertices
/// (legal OBJ), and the mesh one object.
std::vector<MeshObject> obj_objects(std::vector<MeshObject> starts, const Mesh& mesh) {
  if (!starts.empty() && (starts.front().first_vertex > 0 || starts.front().first_triangle > 0)) starts.insert(starts.begin(), MeshObject{"object", 0, 0, 0, 0});
  std::vector<MeshObject> objects;
  for (std::size_t o = 0; o < starts.size(); ++o) {
    MeshObject object = starts[o];
    object.vertex_count = (o + 1 < starts.size() ? starts[o + 1].first_vertex : mesh.vertex_count()) - object.first_vertex;
    object.triangle_count = (o + 1 < starts.size() ? starts[o + 1].first_triangle : mesh.triangle_count()) - object.first_triangle;
    const std::size_t kept = object.name.find_first_not_of(" \t\r");
    object.name = kept == std::string::npos ? fmt::format("object_{}", o) : object.name.substr(kept, object.name.find_last_not_of(" \t\r") - kept + 1);
    if (object.vertex_count > 0 || object.triangle_count > 0) objects.push_back(std::move(object));
  }
  if (objects.size() < 2 || !objects_problem(objects, mesh.vertex_count(), mesh.triangles).empty()) return {};
  return objects;
}

}  // namespace

Mesh parse_obj(std::string_view text, const std::string& source) {
  std::vector<float> positions;
  std::vector<float> uvs;
  std::vector<std::int32_t> triangles;
  std::vector<std::int32_t> triangle_uvs;
  std::vector<std::int32_t> polygon;
  std::vector<std::int32_t> polygon_uvs;
  bool any_uv_corner = false;
  long long normal_count = 0;
  std::vector<MeshObject> objects;  // where each `o` starts; counts filled in at the end

  TextLines lines(text, source);
  while (lines.next()) {
    Tokens tokens(lines.line());
    const std::string_view keyword = tokens.next();
    if (keyword == "v") {
      for (int c = 0; c < 3; ++c) {
        const std::string_view token = tokens.next();
        if (token.empty()) lines.fail("vertex has fewer than 3 coordinates (truncated file?)");
        positions.push_back(parse_float(token, lines));
      }
      check_vertex_count(static_cast<long long>(positions.size() / 3), source);
    } else if (keyword == "vt") {
      const std::string_view u = tokens.next();
      if (u.empty()) lines.fail("vt without coordinates");
      const std::string_view v = tokens.next();  // a 1D texture coordinate is legal OBJ
      uvs.push_back(parse_float(u, lines));
      uvs.push_back(v.empty() ? 0.0f : parse_float(v, lines));
    } else if (keyword == "vn") {
      ++normal_count;
    } else if (keyword == "f") {
      polygon.clear();
      polygon_uvs.clear();
      const long long vertex_total = static_cast<long long>(positions.size() / 3);
      const long long uv_total = static_cast<long long>(uvs.size() / 2);
      for (std::string_view corner = tokens.next(); !corner.empty(); corner = tokens.next()) {
        const std::size_t slash = corner.find('/');
        polygon.push_back(resolve_index(corner.substr(0, slash), vertex_total, "vertex", lines));
        std::int32_t uv = -1;
        if (slash != std::string_view::npos) {
          const std::string_view after = corner.substr(slash + 1);
          const std::size_t second = after.find('/');
          const std::string_view uv_token = after.substr(0, second);
          if (!uv_token.empty()) uv = resolve_index(uv_token, uv_total, "texcoord", lines);
          if (second != std::string_view::npos && !after.substr(second + 1).empty()) {
            resolve_index(after.substr(second + 1), normal_count, "normal", lines);
          }
        }
        polygon_uvs.push_back(uv);
        any_uv_corner = any_uv_corner || uv >= 0;
      }
      if (polygon.size() < 3) {
        lines.fail(fmt::format("face has {} corners, expected at least 3 (truncated file?)",
                               polygon.size()));
      }
      append_triangle_fan(polygon, triangles);
      append_triangle_fan(polygon_uvs, triangle_uvs);
    } else if (keyword == "o") {
      objects.push_back({std::string(lines.line().substr(lines.line().find('o') + 1)), static_cast<int>(positions.size() / 3), 0,
                         static_cast<int>(triangles.size() / 3), 0});
    }
    // Other statements (vn, vp, g, s, usemtl, mtllib, l, p, comments) carry nothing a pose
    // transfer keeps.
  }

  Mesh mesh;
  mesh.vertices = Eigen::Map<const Vertices>(positions.data(), static_cast<Eigen::Index>(positions.size() / 3), 3);
  mesh.triangles = to_triangles(triangles);
  if (any_uv_corner) {
    mesh.texcoords = Eigen::Map<const TexCoords>(uvs.data(), static_cast<Eigen::Index>(uvs.size() / 2), 2);
    mesh.triangle_texcoords = to_triangles(triangle_uvs);
  }
  mesh.objects = obj_objects(std::move(objects), mesh);
  validate_mesh(mesh, source);
  return mesh;
}

Mesh read_obj(const std::filesystem::path& path) {
  return parse_obj(read_file_bytes(path), path.string());
}

void write_obj(const std::filesystem::path& path, const Mesh& mesh) {
  write_file_atomically(path, [&](std::ostream& stream) {
    fmt::memory_buffer out;
    fmt::format_to(std::back_inserter(out), "# skinpose: {} vertices, {} triangles\n",
                   mesh.vertex_count(), mesh.triangle_count());
    const bool has_uvs = mesh.triangle_texcoords.rows() == mesh.triangles.rows() &&
                         mesh.triangle_texcoords.rows() > 0;
    if (has_uvs) {
      for (Eigen::Index t = 0; t < mesh.texcoords.rows(); ++t) {
        fmt::format_to(std::back_inserter(out), "vt {} {}\n", mesh.texcoords(t, 0), mesh.texcoords(t, 1));
      }
    }
    // Each object as exporters write one: `o`, its vertices, its faces (indices stay global).
    const std::vector<MeshObject> objects =
        mesh.objects.empty() ? std::vector<MeshObject>{{"", 0, mesh.vertex_count(), 0, mesh.triangle_count()}} : mesh.objects;
    for (const MeshObject& object : objects) {
      if (!mesh.objects.empty()) fmt::format_to(std::back_inserter(out), "o {}\n", object.name);
      for (int v = object.first_vertex; v < object.first_vertex + object.vertex_count; ++v) {
        fmt::format_to(std::back_inserter(out), "v {} {} {}\n", mesh.vertices(v, 0),
                       mesh.vertices(v, 1), mesh.vertices(v, 2));
      }
      for (int f = object.first_triangle; f < object.first_triangle + object.triangle_count; ++f) {
        out.push_back('f');
        for (int c = 0; c < 3; ++c) {
          const int uv = has_uvs ? mesh.triangle_texcoords(f, c) : -1;
          if (uv >= 0) {
            fmt::format_to(std::back_inserter(out), " {}/{}", mesh.triangles(f, c) + 1, uv + 1);
          } else {
            fmt::format_to(std::back_inserter(out), " {}", mesh.triangles(f, c) + 1);
          }
        }
        out.push_back('\n');
      }
    }
    stream.write(out.data(), static_cast<std::streamsize>(out.size()));
  });
}

}  // namespace skinpose
