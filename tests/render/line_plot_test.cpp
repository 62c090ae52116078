#include "skinpose/render/line_plot.h"

#include <cmath>

#include <gtest/gtest.h>

#include "skinpose/render/bitmap_font.h"
#include "skinpose/util/error.h"

namespace skinpose {
namespace {

int pixels_of(const Image& image, const std::array<std::uint8_t, 3>& color, int x0 = 0, int x1 = -1) {
  if (x1 < 0) x1 = image.width;
  int count = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = x0; x < x1; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      count += p[0] == color[0] && p[1] == color[1] && p[2] == color[2];
    }
  }
  return count;
}

TEST(BitmapFont, DrawsInkInsideTheTextBoxOnly) {
  Image image(60, 20, 255);
  draw_text(image, 5, 5, "PMD 1.5%", {0, 0, 0});
  EXPECT_EQ(text_width("PMD 1.5%"), 8 * kGlyphAdvance - 1);
  int inside = 0, outside = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const bool ink = image.pixel(x, y)[0] == 0;
      const bool in_box = x >= 5 && x < 5 + text_width("PMD 1.5%") && y >= 5 && y < 5 + kGlyphHeight;
      (in_box ? inside : outside) += ink;
    }
  }
  EXPECT_GT(inside, 60);
  EXPECT_EQ(outside, 0);
  // Lower case draws as upper case; an unknown character is a blank of one advance.
  Image lower(30, 10, 255), upper(30, 10, 255), blank(30, 10, 255);
  draw_text(lower, 0, 0, "pmd", {0, 0, 0});
  draw_text(upper, 0, 0, "PMD", {0, 0, 0});
  draw_text(blank, 0, 0, "~", {0, 0, 0});
  EXPECT_EQ(lower.rgb, upper.rgb);
  EXPECT_EQ(pixels_of(blank, {0, 0, 0}), 0);
  // Text running off the image is clipped, not written out of bounds.
  draw_text(image, 50, 15, "WWWW", {0, 0, 0}, 3);
}

TEST(LinePlot, RisingSeriesIsDrawnLowLeftAndHighRight) {
  PlotSeries rising{"rising", {0, 1, 2, 3}, {0, 10, 20, 30}, series_color(0)};
  PlotSeries flat{"flat", {0, 3}, {15, 15}, series_color(1)};
  const Image image = plot_lines({rising, flat}, {.width = 400, .height = 300, .title = "test", .x_label = "x", .y_label = "y"});
  ASSERT_EQ(image.width, 400);
  ASSERT_EQ(image.height, 300);
  // The rising line's pixels: the lower half of the plot holds them on the left, the upper on the right.
  double left_mean_y = 0, right_mean_y = 0;
  int left_count = 0, right_count = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      if (p[0] != rising.color[0] || p[1] != rising.color[1] || p[2] != rising.color[2]) continue;
      if (x < image.width / 3) left_mean_y += y, ++left_count;
      if (x > image.width * 2 / 3 && x < image.width - 80) right_mean_y += y, ++right_count;  // not the legend
    }
  }
  ASSERT_GT(left_count, 50);
  ASSERT_GT(right_count, 50);
  EXPECT_GT(left_mean_y / left_count, right_mean_y / right_count + 60);
  // The flat series is a horizontal run of its colour across the plot.
  EXPECT_GT(pixels_of(image, flat.color), 2 * 250);
}

TEST(LinePlot, RefusesSeriesThatCannotBeDrawn) {
  EXPECT_THROW(plot_lines({}), InvalidInputError);
  EXPECT_THROW(plot_lines({PlotSeries{"a", {0, 1}, {1}, {}}}), InvalidInputError);
  EXPECT_THROW(plot_lines({PlotSeries{"a", {0, 1}, {1, NAN}, {}}}), InvalidInputError);
  // One point, or all y = 0, still plots.
  EXPECT_NO_THROW(plot_lines({PlotSeries{"a", {2}, {0}, {}}}));
}

}  // namespace
}  // namespace skinpose
