#pragma once
/// \file zero_ad_seeds.h
/// A small 0 A.D. mesh and animation, spelled out byte by byte (io/zero_ad_io.h gives the
/// layout): the seeds of the pmd and psa targets, and the mesh the psa target plays against.
/// A triangle on two bones (bone 1 rests at x = 1), and a two-key clip that raises bone 1.

#include <cstdint>
#include <initializer_list>
#include <string>

namespace skinpose::fuzz {

/// Little-endian values appended to a byte string.
class LittleEndian {
 public:
  template <typename T>
  LittleEndian& operator<<(T value) {
    bytes_.append(reinterpret_cast<const char*>(&value), sizeof(T));
    return *this;
  }
  LittleEndian& floats(std::initializer_list<float> values) {
    for (const float f : values) *this << f;
    return *this;
  }
  LittleEndian& text(const char* four) {
    bytes_.append(four, 4);
    return *this;
  }
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

inline std::string seed_pmd() {
  LittleEndian out;
  out.text("PSMD") << std::uint32_t{4} << std::uint32_t{0} << std::uint32_t{3} << std::uint32_t{1};
  const float corners[3][3] = {{0, 0, 0}, {1, 0, 0}, {0.5f, 1, 0}};
  const std::uint8_t bones[3][2] = {{0, 255}, {1, 255}, {0, 1}};
  for (int v = 0; v < 3; ++v) {
    out.floats({corners[v][0], corners[v][1], corners[v][2], 0, 0, 1, 0, 0});  // position, normal, UV
    out << bones[v][0] << bones[v][1] << std::uint8_t{255} << std::uint8_t{255};
    out.floats({bones[v][1] == 255 ? 1.0f : 0.5f, bones[v][1] == 255 ? 0.0f : 0.5f, 0, 0});
  }
  out << std::uint32_t{1} << std::uint16_t{0} << std::uint16_t{1} << std::uint16_t{2};
  out << std::uint32_t{2};
  out.floats({0, 0, 0, 0, 0, 0, 1}).floats({1, 0, 0, 0, 0, 0, 1});  // rest states: translation, quaternion
  out << std::uint32_t{0};                                           // prop points
  return out.bytes();
}

inline std::string seed_psa() {
  LittleEndian out;
  out.text("PSSA") << std::uint32_t{1} << std::uint32_t{0} << std::uint32_t{4};
  out.text("clip") << 100.0f << std::uint32_t{2} << std::uint32_t{2};
  out.floats({0, 0, 0, 0, 0, 0, 1}).floats({1, 0, 0, 0, 0, 0, 1});
  out.floats({0, 0, 0, 0, 0, 0, 1}).floats({1, 1, 0, 0, 0, 0.3826834f, 0.9238795f});
  return out.bytes();
}

}  // namespace skinpose::fuzz
