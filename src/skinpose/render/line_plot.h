#pragma once
/// \file line_plot.h
/// Line charts as PNG-ready images: a few series against a shared x axis, with ticks, axis
/// labels and a legend in the 5×7 bitmap font. The y axis starts at 0.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "skinpose/render/image.h"

namespace skinpose {

struct PlotSeries {
  std::string name;
  std::vector<double> x, y;  ///< the same length; drawn in this order, joined by lines
  std::array<std::uint8_t, 3> color{0, 0, 0};
};

struct PlotOptions {
  int width = 720;
  int height = 480;
  std::string title, x_label, y_label;
};

/// InvalidInputError when there is no series, or one whose x and y differ in length or hold
/// a value that is not finite.
Image plot_lines(const std::vector<PlotSeries>& series, const PlotOptions& options = {});

/// Distinct colours for series 0, 1, 2, … (a qualitative palette, repeating after 8).
std::array<std::uint8_t, 3> series_color(int index);

}  // namespace skinpose
