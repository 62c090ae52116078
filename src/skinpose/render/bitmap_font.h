#pragma once
/// \file bitmap_font.h
/// A 5×7 pixel font for labels on plots: digits, upper-case letters (lower case is drawn
/// upper case) and a little punctuation. Characters it lacks are drawn as a blank.

#include <array>
#include <cstdint>
#include <string_view>

#include "skinpose/render/image.h"

namespace skinpose {

inline constexpr int kGlyphWidth = 5;
inline constexpr int kGlyphHeight = 7;
inline constexpr int kGlyphAdvance = kGlyphWidth + 1;

/// Pixels drawn at `scale` × font pixels; (x, y) is the top left corner. Clipped to the image.
void draw_text(Image& image, int x, int y, std::string_view text, const std::array<std::uint8_t, 3>& color, int scale = 1);

/// Width in pixels of `text` at `scale`.
int text_width(std::string_view text, int scale = 1);

}  // namespace skinpose
