// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Static line charts as SVG, for report.md (the plain-text twin of report.html, whose charts
/// the browser draws): written by attcal itself, so the figures need no browser at run time.
///
/// Geometry: a width x height canvas (CSS pixels), the plot area inset by fixed margins; x maps
/// [x_min, x_max] (the data's span) linearly onto the area's width, y maps [y_min, y_max] (the
/// finite values' span, widened by 5 % each side, or +-1 about a constant) onto its height, up.
/// Each series is one or more polylines: a NaN value breaks the line, and so does a jump of
/// more than `wrap / 2` between consecutive values when the series wraps (heading, wrap 360),
/// drawn as the two ends at the plot's edges. Ticks at 1, 2 or 5 times a power of ten, five or
/// so per axis. Every text is escaped.

#include <string>
#include <vector>

namespace attcal::report {

struct SvgSeries {
  std::string label;   ///< the legend's text
  std::string colour;  ///< an SVG colour, "#1f77b4"
  std::vector<double> y;  ///< one per SvgChart::x; NaN: no value
};

struct SvgChart {
  std::string title;
  std::string x_label, y_label;
  std::vector<double> x;  ///< increasing
  std::vector<SvgSeries> series;
  double wrap = 0.0;      ///< > 0: values are modulo this (heading: 360), [0, wrap) drawn
  double width = 800.0, height = 260.0;
};

/// The plot's mapping of data to canvas coordinates.
struct SvgAxes {
  double x_min = 0.0, x_max = 1.0, y_min = 0.0, y_max = 1.0;  ///< data units
  double left = 0.0, right = 0.0, top = 0.0, bottom = 0.0;    ///< the plot area, canvas pixels
  double px(double x) const { return left + (x - x_min) / (x_max - x_min) * (right - left); }
  double py(double y) const { return bottom - (y - y_min) / (y_max - y_min) * (bottom - top); }
};

/// The axes `svg_line_chart` draws `chart` with.
SvgAxes svg_axes(const SvgChart& chart);

/// The chart as a standalone SVG document.
std::string svg_line_chart(const SvgChart& chart);

}  // namespace attcal::report
