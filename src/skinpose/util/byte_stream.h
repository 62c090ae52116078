#pragma once
/// \file byte_stream.h
/// Values packed into bytes and read back, for what crosses from a child process to its
/// parent (isolated_call.h). Native byte order: both ends are the same program. The reader
/// checks every size against the bytes left, so a cut or garbled reply is a ParseError.

#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <type_traits>

#include "skinpose/util/error.h"

namespace skinpose {

class ByteWriter {
 public:
  template <typename T>
  void put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes_.append(reinterpret_cast<const char*>(&value), sizeof(T));
  }
  /// `count` values of T, preceded by the count.
  template <typename T>
  void put_array(const T* values, std::uint64_t count) {
    static_assert(std::is_trivially_copyable_v<T>);
    put(count);
    bytes_.append(reinterpret_cast<const char*>(values), count * sizeof(T));
  }
  void put_string(std::string_view text) { put_array(text.data(), text.size()); }

  const std::string& bytes() const { return bytes_; }
  std::string take() { return std::move(bytes_); }

 private:
  std::string bytes_;
};

class ByteReader {
 public:
  /// `source` names the bytes in errors.
  ByteReader(std::string_view bytes, std::string source) : bytes_(bytes), source_(std::move(source)) {}
  ByteReader(std::string&& bytes, std::string source) = delete;  // would outlive its bytes

  template <typename T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    T value;
    std::memcpy(&value, take(sizeof(T)), sizeof(T));
    return value;
  }
  /// The count get_array would read, checked against the bytes left for `element_size` each.
  std::uint64_t get_count(std::size_t element_size) {
    const auto count = get<std::uint64_t>();
    if (element_size > 0 && count > (bytes_.size() - offset_) / element_size) cut_short();
    return count;
  }
  /// Reads `count` values of T into `out` (room for them is the caller's).
  template <typename T>
  void get_values(T* out, std::uint64_t count) {
    static_assert(std::is_trivially_copyable_v<T>);
    if (count > 0) std::memcpy(out, take(count * sizeof(T)), count * sizeof(T));
  }
  std::string get_string() {
    std::string text(get_count(1), '\0');
    get_values(text.data(), text.size());
    return text;
  }
  bool at_end() const { return offset_ == bytes_.size(); }

 private:
  const char* take(std::size_t size) {
    if (size > bytes_.size() - offset_) cut_short();
    const char* at = bytes_.data() + offset_;
    offset_ += size;
    return at;
  }
  [[noreturn]] void cut_short() const { throw ParseError(source_ + ": its reader's reply is cut short"); }

  std::string_view bytes_;
  std::size_t offset_ = 0;
  std::string source_;
};

}  // namespace skinpose
