#include "skinpose/util/npz.h"

#include <algorithm>
#include <bit>
#include <cstring>
#include <memory>
#include <numeric>

#include <fmt/format.h>

#include "skinpose/util/error.h"
#include "skinpose/util/zip_archive.h"

namespace skinpose {

namespace {

constexpr std::string_view kMagic = "\x93NUMPY";

/// The value after `'key':` in a .npy header dict.
std::string header_value(const std::string& header, const std::string& key, const std::string& source) {
  const std::size_t at = header.find("'" + key + "'");
  if (at == std::string::npos) throw ParseError(fmt::format("{}: npy header has no '{}'", source, key));
  std::size_t start = header.find(':', at) + 1;
  while (start < header.size() && header[start] == ' ') ++start;
  std::size_t end = start;
  if (header[start] == '(') end = header.find(')', start) + 1;
  else if (header[start] == '\'') end = header.find('\'', start + 1) + 1;
  else while (end < header.size() && header[end] != ',' && header[end] != '}') ++end;
  return header.substr(start, end - start);
}

template <typename T>
double load(const unsigned char* raw, bool swap) {
  unsigned char bytes[sizeof(T)];
  std::memcpy(bytes, raw, sizeof(T));
  if (swap) std::reverse(bytes, bytes + sizeof(T));
  T value;
  std::memcpy(&value, bytes, sizeof(T));
  return static_cast<double>(value);
}

}  // namespace

std::int64_t NpyArray::size() const {
  return std::accumulate(shape.begin(), shape.end(), std::int64_t{1}, std::multiplies<>());
}

NpyArray parse_npy(std::string_view bytes, const std::string& source) {
  if (bytes.size() < 10 || bytes.substr(0, 6) != kMagic) throw ParseError(fmt::format("{}: not a .npy array", source));
  const int major = static_cast<unsigned char>(bytes[6]);
  std::size_t header_length = 0;
  std::size_t header_start = 0;
  if (major == 1) {
    header_length = static_cast<unsigned char>(bytes[8]) | (static_cast<std::size_t>(static_cast<unsigned char>(bytes[9])) << 8);
    header_start = 10;
  } else {
    if (bytes.size() < 12) throw ParseError(fmt::format("{}: truncated .npy header", source));
    for (int i = 0; i < 4; ++i) header_length |= static_cast<std::size_t>(static_cast<unsigned char>(bytes[8 + i])) << (8 * i);
    header_start = 12;
  }
  if (header_start + header_length > bytes.size()) throw ParseError(fmt::format("{}: truncated .npy header", source));
  const std::string header(bytes.substr(header_start, header_length));
  const std::string descr = header_value(header, "descr", source);
  const bool fortran = header_value(header, "fortran_order", source) == "True";
  const std::string shape_text = header_value(header, "shape", source);

  NpyArray array;
  for (std::size_t i = 1; i < shape_text.size();) {
    while (i < shape_text.size() && (shape_text[i] == ' ' || shape_text[i] == ',')) ++i;
    if (i >= shape_text.size() || shape_text[i] == ')') break;
    std::size_t end = i;
    while (end < shape_text.size() && std::isdigit(static_cast<unsigned char>(shape_text[end]))) ++end;
    // A dimension can never exceed the bytes that hold it: longer digit strings are damage.
    if (end == i || end - i > 12) throw ParseError(fmt::format("{}: bad npy shape {}", source, shape_text));
    array.shape.push_back(std::stoll(shape_text.substr(i, end - i)));
    i = end;
  }
  if (descr.size() < 5) throw ParseError(fmt::format("{}: bad npy dtype {}", source, descr));
  const char order = descr[1];
  const char kind = descr[2];
  const std::string width_text = descr.substr(3, descr.size() - 4);
  const int width = width_text.size() == 1 && std::isdigit(static_cast<unsigned char>(width_text[0])) ? width_text[0] - '0' : 0;
  const bool swap = (order == '>') != (std::endian::native == std::endian::big) && order != '|';
  if (width < 1 || width > 8) throw ParseError(fmt::format("{}: unsupported npy dtype {}", source, descr));
  // The product of the dimensions, bounded by the data so that it cannot overflow.
  std::int64_t count = 1;
  for (const std::int64_t extent : array.shape) {
    if (extent != 0 && count > static_cast<std::int64_t>(bytes.size()) / extent) {
      throw ParseError(fmt::format("{}: truncated: npy data shorter than shape {} of {}", source, shape_text, descr));
    }
    count *= extent;
  }
  const std::size_t data_start = header_start + header_length;
  if (data_start + static_cast<std::size_t>(count * width) > bytes.size()) {
    throw ParseError(fmt::format("{}: truncated: npy data shorter than shape {} of {}", source, shape_text, descr));
  }
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data() + data_start);
  std::vector<double> values(static_cast<std::size_t>(count));
  for (std::int64_t i = 0; i < count; ++i) {
    const unsigned char* raw = data + i * width;
    double value = 0.0;
    if (kind == 'f' && width == 4) value = load<float>(raw, swap);
    else if (kind == 'f' && width == 8) value = load<double>(raw, swap);
    else if ((kind == 'i') && width == 1) value = load<std::int8_t>(raw, false);
    else if ((kind == 'u' || kind == 'b') && width == 1) value = load<std::uint8_t>(raw, false);
    else if (kind == 'i' && width == 2) value = load<std::int16_t>(raw, swap);
    else if (kind == 'u' && width == 2) value = load<std::uint16_t>(raw, swap);
    else if (kind == 'i' && width == 4) value = load<std::int32_t>(raw, swap);
    else if (kind == 'u' && width == 4) value = load<std::uint32_t>(raw, swap);
    else if (kind == 'i' && width == 8) value = load<std::int64_t>(raw, swap);
    else if (kind == 'u' && width == 8) value = load<std::uint64_t>(raw, swap);
    else throw ParseError(fmt::format("{}: unsupported npy dtype {}", source, descr));
    values[static_cast<std::size_t>(i)] = value;
  }
  if (fortran && array.shape.size() > 1) {
    // Fortran order: the first index varies fastest. Reorder to row-major.
    array.values.resize(values.size());
    const std::size_t dims = array.shape.size();
    std::vector<std::int64_t> index(dims, 0);
    for (std::int64_t f = 0; f < count; ++f) {
      std::int64_t row_major = 0;
      for (std::size_t d = 0; d < dims; ++d) row_major = row_major * array.shape[d] + index[d];
      array.values[static_cast<std::size_t>(row_major)] = values[static_cast<std::size_t>(f)];
      for (std::size_t d = 0; d < dims && ++index[d] == array.shape[d]; ++d) index[d] = 0;
    }
  } else {
    array.values = std::move(values);
  }
  return array;
}

std::string encode_npy(const NpyArray& array, NpyType type) {
  // NumPy's tuple syntax: "()", "(5,)", "(3, 4)".
  std::string shape = "(";
  for (std::size_t d = 0; d < array.shape.size(); ++d) shape += (d == 0 ? "" : ", ") + std::to_string(array.shape[d]);
  shape += array.shape.size() == 1 ? ",)" : ")";
  const bool single = type == NpyType::float32;
  std::string header = fmt::format("{{'descr': '{}', 'fortran_order': False, 'shape': {}, }}", single ? "<f4" : "<f8", shape);
  while ((10 + header.size() + 1) % 64 != 0) header += ' ';
  header += '\n';
  std::string out(kMagic);
  out += '\x01';
  out += '\x00';
  out += static_cast<char>(header.size() & 0xff);
  out += static_cast<char>(header.size() >> 8);
  out += header;
  out.reserve(out.size() + array.values.size() * (single ? 4 : 8));
  for (const double value : array.values) {
    unsigned char raw[8];
    const float narrow = static_cast<float>(value);
    if (single) std::memcpy(raw, &narrow, 4);
    else std::memcpy(raw, &value, 8);
    const int width = single ? 4 : 8;
    if (std::endian::native == std::endian::big) std::reverse(raw, raw + width);
    out.append(reinterpret_cast<const char*>(raw), static_cast<std::size_t>(width));
  }
  return out;
}

std::map<std::string, NpyArray> read_npz(const std::filesystem::path& path) {
  std::map<std::string, NpyArray> arrays;
  for (const auto& [entry, bytes] : read_zip_entries(path)) {
    std::string name = entry;
    if (name.ends_with(".npy")) name.resize(name.size() - 4);
    arrays[name] = parse_npy(bytes, path.string() + ":" + name);
  }
  return arrays;
}

void write_npz(const std::filesystem::path& path, const std::map<std::string, NpyArray>& arrays, NpyType type) {
  std::vector<std::pair<std::string, std::string>> entries;
  for (const auto& [name, array] : arrays) entries.emplace_back(name + ".npy", encode_npy(array, type));
  write_zip_entries(path, entries);
}

}  // namespace skinpose
