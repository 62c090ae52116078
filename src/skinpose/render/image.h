#pragma once
/// \file image.h
/// An 8-bit RGB image and PNG output.

#include <cstdint>
#include <filesystem>
#include <vector>

namespace skinpose {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  ///< [height, width, 3], rows top to bottom

  Image() = default;
  Image(int w, int h, std::uint8_t gray) : width(w), height(h), rgb(static_cast<std::size_t>(w) * h * 3, gray) {}
  std::uint8_t* pixel(int x, int y) { return rgb.data() + (static_cast<std::size_t>(y) * width + x) * 3; }
  const std::uint8_t* pixel(int x, int y) const { return rgb.data() + (static_cast<std::size_t>(y) * width + x) * 3; }
};

/// Writes a PNG atomically; IoError when that fails.
void write_png(const std::filesystem::path& path, const Image& image);

}  // namespace skinpose
