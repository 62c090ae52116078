#include "skinpose/io/ply_io.h"

#include <bit>
#include <cstring>
#include <optional>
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

enum class ScalarType { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

std::optional<ScalarType> scalar_type(std::string_view name) {
  if (name == "char" || name == "int8") return ScalarType::int8;
  if (name == "uchar" || name == "uint8") return ScalarType::uint8;
  if (name == "short" || name == "int16") return ScalarType::int16;
  if (name == "ushort" || name == "uint16") return ScalarType::uint16;
  if (name == "int" || name == "int32") return ScalarType::int32;
  if (name == "uint" || name == "uint32") return ScalarType::uint32;
  if (name == "float" || name == "float32") return ScalarType::float32;
  if (name == "double" || name == "float64") return ScalarType::float64;
  return std::nullopt;
}

std::size_t byte_size(ScalarType type) {
  switch (type) {
    case ScalarType::int8: case ScalarType::uint8: return 1;
    case ScalarType::int16: case ScalarType::uint16: return 2;
    case ScalarType::int32: case ScalarType::uint32: case ScalarType::float32: return 4;
    case ScalarType::float64: return 8;
  }
  return 0;
}

bool is_floating(ScalarType type) {
  return type == ScalarType::float32 || type == ScalarType::float64;
}

struct Property {
  std::string name;
  ScalarType type = ScalarType::float32;
  bool is_list = false;
  ScalarType count_type = ScalarType::uint8;
};

struct Element {
  std::string name;
  long long count = 0;
  std::vector<Property> properties;
};

struct Header {
  PlyFormat format = PlyFormat::ascii;
  std::vector<Element> elements;
  std::size_t body_offset = 0;
};

Header parse_header(std::string_view bytes, const std::string& source) {
  TextLines lines(bytes, source);
  if (!lines.next() || lines.line() != "ply") {
    throw ParseError(fmt::format("{}: not a PLY file (first line is not 'ply')", source));
  }
  Header header;
  bool have_format = false;
  while (true) {
    if (!lines.next()) lines.fail("header has no end_header line (truncated file?)");
    Tokens tokens(lines.line());
    const std::string_view keyword = tokens.next();
    if (keyword == "end_header") break;
    if (keyword == "comment" || keyword == "obj_info" || keyword.empty()) continue;
    if (keyword == "format") {
      const std::string_view name = tokens.next();
      if (name == "ascii") header.format = PlyFormat::ascii;
      else if (name == "binary_little_endian") header.format = PlyFormat::binary_little_endian;
      else if (name == "binary_big_endian") header.format = PlyFormat::binary_big_endian;
      else lines.fail(fmt::format("unknown PLY format '{}'", name));
      have_format = true;
    } else if (keyword == "element") {
      Element element;
      element.name = std::string(tokens.next());
      element.count = parse_integer(tokens.next(), lines);
      if (element.count < 0) lines.fail("negative element count");
      if (element.name == "vertex") check_vertex_count(element.count, source);
      header.elements.push_back(std::move(element));
    } else if (keyword == "property") {
      if (header.elements.empty()) lines.fail("property before any element");
      Property property;
      std::string_view type_name = tokens.next();
      if (type_name == "list") {
        property.is_list = true;
        const auto count_type = scalar_type(tokens.next());
        if (!count_type || is_floating(*count_type)) lines.fail("list count type must be an integer type");
        property.count_type = *count_type;
        type_name = tokens.next();
      }
      const auto type = scalar_type(type_name);
      if (!type) lines.fail(fmt::format("unknown property type '{}'", type_name));
      property.type = *type;
      property.name = std::string(tokens.next());
      if (property.name.empty()) lines.fail("property without a name");
      header.elements.back().properties.push_back(std::move(property));
    } else {
      lines.fail(fmt::format("unknown header line '{}'", keyword));
    }
  }
  if (!have_format) throw ParseError(fmt::format("{}: PLY header has no format line", source));
  header.body_offset = lines.position();
  return header;
}

/// Values of the body in file order: binary.
class BinaryValues {
 public:
  BinaryValues(std::string_view body, bool big_endian, const std::string& source)
      : body_(body), swap_(big_endian != (std::endian::native == std::endian::big)), source_(source) {}

  void begin_instance(const Element& element, long long index) {
    element_ = &element;
    index_ = index;
  }

  double next(ScalarType type) {
    const std::size_t size = byte_size(type);
    if (position_ + size > body_.size()) {
      throw ParseError(fmt::format("{}: truncated: data ends inside {} {} of {}", source_,
                                   element_->name, index_, element_->count));
    }
    unsigned char raw[8];
    std::memcpy(raw, body_.data() + position_, size);
    position_ += size;
    if (swap_) std::reverse(raw, raw + size);
    return decode(raw, type);
  }

  void finish() {}

 private:
  static double decode(const unsigned char* raw, ScalarType type) {
    switch (type) {
      case ScalarType::int8: return load<std::int8_t>(raw);
      case ScalarType::uint8: return load<std::uint8_t>(raw);
      case ScalarType::int16: return load<std::int16_t>(raw);
      case ScalarType::uint16: return load<std::uint16_t>(raw);
      case ScalarType::int32: return load<std::int32_t>(raw);
      case ScalarType::uint32: return load<std::uint32_t>(raw);
      case ScalarType::float32: return load<float>(raw);
      case ScalarType::float64: return load<double>(raw);
    }
    return 0.0;
  }
  template <typename T>
  static double load(const unsigned char* raw) {
    T value;
    std::memcpy(&value, raw, sizeof(T));
    return static_cast<double>(value);
  }

  std::string_view body_;
  bool swap_;
  const std::string& source_;
  std::size_t position_ = 0;
  const Element* element_ = nullptr;
  long long index_ = 0;
};

/// Values of the body in file order: ascii, one element instance per line.
class AsciiValues {
 public:
  AsciiValues(std::string_view body, int header_lines, const std::string& source)
      : lines_(body, source), tokens_(std::string_view()), line_offset_(header_lines), source_(source) {}

  void begin_instance(const Element& element, long long index) {
    do {
      if (!lines_.next()) {
        throw ParseError(fmt::format("{}: truncated: {} {} of {} is missing", source_,
                                     element.name, index, element.count));
      }
      tokens_ = Tokens(lines_.line());
    } while (tokens_.empty());
  }

  double next(ScalarType type) {
    const std::string_view token = tokens_.next();
    if (token.empty()) fail("line has fewer values than the element's properties");
    if (is_floating(type)) return parse_float(token, lines_);
    return static_cast<double>(parse_integer(token, lines_));
  }

  void finish() {}

 private:
  [[noreturn]] void fail(std::string_view message) const {
    throw ParseError(fmt::format("{}:{}: {}", source_, lines_.line_number() + line_offset_, message));
  }

  TextLines lines_;
  Tokens tokens_;
  int line_offset_;
  const std::string& source_;
};

template <typename Values>
Mesh read_body(const Header& header, Values& values, const std::string& source) {
  std::vector<float> positions;
  std::vector<std::int32_t> triangles;
  std::vector<std::int32_t> polygon;
  long long vertex_count = 0;
  for (const Element& element : header.elements) {
    const bool is_vertex = element.name == "vertex";
    const bool is_face = element.name == "face";
    int axis_of[3] = {-1, -1, -1};  // property index of x, y, z
    int index_list = -1;
    for (std::size_t p = 0; p < element.properties.size(); ++p) {
      const Property& property = element.properties[p];
      if (is_vertex && !property.is_list) {
        if (property.name == "x") axis_of[0] = static_cast<int>(p);
        if (property.name == "y") axis_of[1] = static_cast<int>(p);
        if (property.name == "z") axis_of[2] = static_cast<int>(p);
      }
      if (is_face && property.is_list &&
          (property.name == "vertex_indices" || property.name == "vertex_index")) {
        index_list = static_cast<int>(p);
      }
    }
    if (is_vertex) {
      if (axis_of[0] < 0 || axis_of[1] < 0 || axis_of[2] < 0) {
        throw ParseError(fmt::format("{}: vertex element lacks an x, y or z property", source));
      }
      vertex_count = element.count;
      positions.reserve(static_cast<std::size_t>(element.count) * 3);
    }
    if (is_face && index_list < 0) {
      throw ParseError(fmt::format("{}: face element has no vertex_indices list", source));
    }
    // An element without properties holds no bytes, however many instances it declares.
    const long long instances = element.properties.empty() ? 0 : element.count;
    for (long long i = 0; i < instances; ++i) {
      values.begin_instance(element, i);
      float xyz[3] = {0, 0, 0};
      for (std::size_t p = 0; p < element.properties.size(); ++p) {
        const Property& property = element.properties[p];
        if (!property.is_list) {
          const double value = values.next(property.type);
          for (int axis = 0; axis < 3; ++axis) {
            if (axis_of[axis] == static_cast<int>(p)) xyz[axis] = static_cast<float>(value);
          }
          continue;
        }
        const double count = values.next(property.count_type);
        if (count < 0) throw ParseError(fmt::format("{}: negative list length in {} {}", source, element.name, i));
        const bool keep = static_cast<int>(p) == index_list;
        if (keep) polygon.clear();
        for (long long k = 0; k < static_cast<long long>(count); ++k) {
          const double value = values.next(property.type);
          if (!keep) continue;
          if (value < 0 || value >= static_cast<double>(vertex_count)) {
            throw InvalidInputError(fmt::format(
                "{}: face {} references vertex {}, but the file has {} vertices", source, i,
                static_cast<long long>(value), vertex_count));
          }
          polygon.push_back(static_cast<std::int32_t>(value));
        }
        if (keep) {
          if (polygon.size() < 3) {
            throw ParseError(fmt::format("{}: face {} has {} corners, expected at least 3", source, i, polygon.size()));
          }
          append_triangle_fan(polygon, triangles);
        }
      }
      if (is_vertex) positions.insert(positions.end(), xyz, xyz + 3);
    }
  }
  values.finish();
  Mesh mesh;
  mesh.vertices = Eigen::Map<const Vertices>(positions.data(), static_cast<Eigen::Index>(positions.size() / 3), 3);
  mesh.triangles = to_triangles(triangles);
  return mesh;
}

int count_lines(std::string_view text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

template <typename T>
void put(std::string& out, T value, bool swap) {
  unsigned char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  if (swap) std::reverse(raw, raw + sizeof(T));
  out.append(reinterpret_cast<const char*>(raw), sizeof(T));
}

}  // namespace

Mesh parse_ply(std::string_view bytes, const std::string& source) {
  const Header header = parse_header(bytes, source);
  const std::string_view body = bytes.substr(header.body_offset);
  Mesh mesh;
  if (header.format == PlyFormat::ascii) {
    AsciiValues values(body, count_lines(bytes.substr(0, header.body_offset)), source);
    mesh = read_body(header, values, source);
  } else {
    BinaryValues values(body, header.format == PlyFormat::binary_big_endian, source);
    mesh = read_body(header, values, source);
  }
  validate_mesh(mesh, source);
  return mesh;
}

Mesh read_ply(const std::filesystem::path& path) {
  return parse_ply(read_file_bytes(path), path.string());
}

void write_ply(const std::filesystem::path& path, const Mesh& mesh, PlyFormat format) {
  const char* format_name = format == PlyFormat::ascii                  ? "ascii"
                            : format == PlyFormat::binary_little_endian ? "binary_little_endian"
                                                                        : "binary_big_endian";
  std::string out = fmt::format(
      "ply\nformat {} 1.0\ncomment written by skinpose\nelement vertex {}\nproperty float x\n"
      "property float y\nproperty float z\nelement face {}\nproperty list uchar int "
      "vertex_indices\nend_header\n",
      format_name, mesh.vertex_count(), mesh.triangle_count());
  if (format == PlyFormat::ascii) {
    for (int v = 0; v < mesh.vertex_count(); ++v) {
      fmt::format_to(std::back_inserter(out), "{} {} {}\n", mesh.vertices(v, 0), mesh.vertices(v, 1), mesh.vertices(v, 2));
    }
    for (int f = 0; f < mesh.triangle_count(); ++f) {
      fmt::format_to(std::back_inserter(out), "3 {} {} {}\n", mesh.triangles(f, 0), mesh.triangles(f, 1), mesh.triangles(f, 2));
    }
  } else {
    const bool swap = (format == PlyFormat::binary_big_endian) != (std::endian::native == std::endian::big);
    out.reserve(out.size() + mesh.vertices.size() * 4 + mesh.triangles.size() * 4 + mesh.triangles.rows());
    for (Eigen::Index i = 0; i < mesh.vertices.size(); ++i) put(out, mesh.vertices.data()[i], swap);
    for (int f = 0; f < mesh.triangle_count(); ++f) {
      put(out, std::uint8_t{3}, swap);
      for (int c = 0; c < 3; ++c) put(out, mesh.triangles(f, c), swap);
    }
  }
  write_file_atomically(path, [&](std::ostream& stream) {
    stream.write(out.data(), static_cast<std::streamsize>(out.size()));
  });
}

}  // namespace skinpose
