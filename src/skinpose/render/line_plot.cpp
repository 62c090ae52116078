#include "skinpose/render/line_plot.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "skinpose/render/bitmap_font.h"
#include "skinpose/util/error.h"

namespace skinpose {

namespace {

using Color = std::array<std::uint8_t, 3>;

constexpr Color kInk{40, 40, 40};
constexpr Color kGrid{225, 225, 225};

void put(Image& image, int x, int y, const Color& color) {
  if (x < 0 || y < 0 || x >= image.width || y >= image.height) return;
  std::uint8_t* pixel = image.pixel(x, y);
  pixel[0] = color[0], pixel[1] = color[1], pixel[2] = color[2];
}

/// A line `thickness` pixels wide, stepped along its longer axis.
void draw_line(Image& image, double x0, double y0, double x1, double y1, const Color& color, int thickness = 1) {
  const int steps = std::max(1, static_cast<int>(std::ceil(std::max(std::abs(x1 - x0), std::abs(y1 - y0)))));
  const int low = -(thickness - 1) / 2, high = thickness / 2;
  for (int s = 0; s <= steps; ++s) {
    const double t = static_cast<double>(s) / steps;
    const int x = static_cast<int>(std::lround(x0 + t * (x1 - x0))), y = static_cast<int>(std::lround(y0 + t * (y1 - y0)));
    for (int dy = low; dy <= high; ++dy) {
      for (int dx = low; dx <= high; ++dx) put(image, x + dx, y + dy, color);
    }
  }
}

/// 1, 2 or 5 × a power of ten, the smallest at least `rough`.
double nice_step(double rough) {
  const double power = std::pow(10.0, std::floor(std::log10(rough)));
  for (const double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * power >= rough * (1 - 1e-9)) return m * power;
  }
  return 10.0 * power;
}

std::string tick_label(double value) { return fmt::format("{:g}", std::abs(value) < 1e-12 ? 0.0 : value); }

}  // namespace

std::array<std::uint8_t, 3> series_color(int index) {
  static constexpr std::array<Color, 8> palette = {Color{31, 119, 180}, Color{255, 127, 14}, Color{44, 160, 44},  Color{214, 39, 40},
                                                   Color{148, 103, 189}, Color{140, 86, 75},  Color{127, 127, 127}, Color{23, 190, 207}};
  return palette[static_cast<std::size_t>(index) % palette.size()];
}

Image plot_lines(const std::vector<PlotSeries>& series, const PlotOptions& options) {
  if (series.empty()) throw InvalidInputError("plot: no series");
  double x_min = INFINITY, x_max = -INFINITY, y_max = 0;
  for (const PlotSeries& s : series) {
    if (s.x.size() != s.y.size() || s.x.empty()) throw InvalidInputError(fmt::format("plot: series '{}' has {} x and {} y values", s.name, s.x.size(), s.y.size()));
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) throw InvalidInputError(fmt::format("plot: series '{}' has a value that is not finite", s.name));
      x_min = std::min(x_min, s.x[i]), x_max = std::max(x_max, s.x[i]), y_max = std::max(y_max, s.y[i]);
    }
  }
  if (x_max <= x_min) x_max = x_min + 1;
  const double y_step = nice_step(std::max(y_max, 1e-12) / 5);
  const double y_top = y_step * std::max(1.0, std::ceil(y_max / y_step * (1 + 1e-9)));
  const double x_step = nice_step((x_max - x_min) / 5);

  Image image(options.width, options.height, 255);
  // The plot area, with room for ticks and labels left and below, the title above.
  const int left = 16 + kGlyphHeight + 8 + 7 * kGlyphAdvance, right = options.width - 16;
  const int top = 8 + 2 * kGlyphHeight + 10 + kGlyphHeight + 8, bottom = options.height - (16 + 2 * kGlyphHeight + 12);
  const auto px = [&](double x) { return left + (x - x_min) / (x_max - x_min) * (right - left); };
  const auto py = [&](double y) { return bottom - y / y_top * (bottom - top); };

  for (double y = 0; y <= y_top * (1 + 1e-9); y += y_step) {
    draw_line(image, left, py(y), right, py(y), kGrid);
    const std::string label = tick_label(y);
    draw_text(image, left - 6 - text_width(label), static_cast<int>(py(y)) - kGlyphHeight / 2, label, kInk);
  }
  for (double x = std::ceil(x_min / x_step - 1e-9) * x_step; x <= x_max * (1 + 1e-9) + 1e-12; x += x_step) {
    draw_line(image, px(x), top, px(x), bottom, kGrid);
    const std::string label = tick_label(x);
    draw_text(image, static_cast<int>(px(x)) - text_width(label) / 2, bottom + 6, label, kInk);
  }
  draw_line(image, left, bottom, right, bottom, kInk);
  draw_line(image, left, top, left, bottom, kInk);
  draw_text(image, (left + right - text_width(options.x_label)) / 2, options.height - 16 - kGlyphHeight, options.x_label, kInk);
  draw_text(image, 16, top - kGlyphHeight - 8, options.y_label, kInk);
  draw_text(image, (options.width - text_width(options.title, 2)) / 2, 8, options.title, kInk, 2);

  for (const PlotSeries& s : series) {
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (i > 0) draw_line(image, px(s.x[i - 1]), py(s.y[i - 1]), px(s.x[i]), py(s.y[i]), s.color, 2);
      for (int dy = -2; dy <= 2; ++dy) draw_line(image, px(s.x[i]) - 2, py(s.y[i]) + dy, px(s.x[i]) + 2, py(s.y[i]) + dy, s.color);
    }
  }
  // The legend, top right inside the plot area, on white.
  int legend_width = 0;
  for (const PlotSeries& s : series) legend_width = std::max(legend_width, text_width(s.name));
  const int legend_left = right - legend_width - 40, row_height = kGlyphHeight + 6;
  for (int y = top + 4; y < top + 8 + row_height * static_cast<int>(series.size()); ++y) draw_line(image, legend_left - 6, y, right - 4, y, {255, 255, 255});
  for (std::size_t i = 0; i < series.size(); ++i) {
    const int y = top + 8 + row_height * static_cast<int>(i);
    draw_line(image, legend_left, y + kGlyphHeight / 2, legend_left + 20, y + kGlyphHeight / 2, series[i].color, 3);
    draw_text(image, legend_left + 28, y, series[i].name, kInk);
  }
  return image;
}

}  // namespace skinpose
