// SPDX-License-Identifier: MIT
#include "attcal/report/svg_chart.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "html_writer.hpp"

namespace attcal::report {
namespace {

constexpr double kLeft = 64.0, kRight = 12.0, kTop = 30.0, kBottom = 40.0;  // margins, px

/// A tick step of 1, 2 or 5 times a power of ten giving about `count` intervals over `span`.
double tick_step(double span, int count) {
  const double raw = span / count;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0}) {
    if (m * power >= raw) return m * power;
  }
  return 10.0 * power;
}

std::string number(double v, double step) {
  const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
  return fmt::format("{:.{}f}", std::abs(v) < 0.5 * step ? 0.0 : v, decimals);
}

}  // namespace

SvgAxes svg_axes(const SvgChart& chart) {
  SvgAxes a;
  a.left = kLeft;
  a.right = chart.width - kRight;
  a.top = kTop;
  a.bottom = chart.height - kBottom;
  if (!chart.x.empty()) {
    a.x_min = chart.x.front();
    a.x_max = chart.x.back() > chart.x.front() ? chart.x.back() : chart.x.front() + 1.0;
  }
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const SvgSeries& s : chart.series) {
    for (double v : s.y) {
      if (!std::isfinite(v)) continue;
      if (chart.wrap > 0.0) v -= chart.wrap * std::floor(v / chart.wrap);
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  if (!std::isfinite(lo)) lo = 0.0, hi = 1.0;
  const double pad = hi > lo ? 0.05 * (hi - lo) : 1.0;
  a.y_min = lo - pad;
  a.y_max = hi + pad;
  return a;
}

std::string svg_line_chart(const SvgChart& chart) {
  const SvgAxes a = svg_axes(chart);
  std::string s = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0:g}\" height=\"{1:g}\" viewBox=\"0 0 {0:g} {1:g}\" "
      "font-family=\"sans-serif\" font-size=\"11\">\n<rect width=\"{0:g}\" height=\"{1:g}\" fill=\"white\"/>\n",
      chart.width, chart.height);
  s += fmt::format("<text x=\"{:g}\" y=\"18\" font-size=\"13\" font-weight=\"bold\">{}</text>\n", a.left,
                   html::escape(chart.title));
  // Grid and ticks.
  const double xs = tick_step(a.x_max - a.x_min, 8), ys = tick_step(a.y_max - a.y_min, 5);
  for (double t = std::ceil(a.x_min / xs) * xs; t <= a.x_max + 1e-9 * xs; t += xs) {
    s += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{0:.1f}\" y2=\"{2:.1f}\" stroke=\"#ddd\"/>"
                     "<text x=\"{0:.1f}\" y=\"{3:.1f}\" text-anchor=\"middle\">{4}</text>\n",
                     a.px(t), a.top, a.bottom, a.bottom + 14.0, number(t, xs));
  }
  for (double t = std::ceil(a.y_min / ys) * ys; t <= a.y_max + 1e-9 * ys; t += ys) {
    s += fmt::format("<line x1=\"{1:.1f}\" y1=\"{0:.1f}\" x2=\"{2:.1f}\" y2=\"{0:.1f}\" stroke=\"#ddd\"/>"
                     "<text x=\"{3:.1f}\" y=\"{4:.1f}\" text-anchor=\"end\">{5}</text>\n",
                     a.py(t), a.left, a.right, a.left - 4.0, a.py(t) + 4.0, number(t, ys));
  }
  s += fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"none\" stroke=\"#888\"/>\n",
                   a.left, a.top, a.right - a.left, a.bottom - a.top);
  s += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">{}</text>\n", 0.5 * (a.left + a.right),
                   chart.height - 6.0, html::escape(chart.x_label));
  s += fmt::format("<text x=\"14\" y=\"{0:.1f}\" text-anchor=\"middle\" transform=\"rotate(-90 14 {0:.1f})\">{1}</text>\n",
                   0.5 * (a.top + a.bottom), html::escape(chart.y_label));

  // The series: a polyline per unbroken run.
  double legend_x = a.right;
  for (auto it = chart.series.rbegin(); it != chart.series.rend(); ++it) {  // legend right-aligned
    legend_x -= 26.0 + 7.0 * static_cast<double>(it->label.size());
    s += fmt::format("<rect x=\"{:.1f}\" y=\"10\" width=\"10\" height=\"3\" fill=\"{}\"/><text x=\"{:.1f}\" y=\"15\">{}</text>\n",
                     legend_x, html::escape(it->colour), legend_x + 13.0, html::escape(it->label));
  }
  for (const SvgSeries& series : chart.series) {
    std::string points;
    auto flush = [&] {
      if (!points.empty()) {
        s += fmt::format("<polyline fill=\"none\" stroke=\"{}\" stroke-width=\"1\" points=\"{}\"/>\n",
                         html::escape(series.colour), points);
      }
      points.clear();
    };
    auto add = [&](double x, double y) { points += fmt::format("{}{:.1f},{:.1f}", points.empty() ? "" : " ", a.px(x), a.py(y)); };
    double previous = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t i = 0; i < chart.x.size() && i < series.y.size(); ++i) {
      double v = series.y[i];
      if (!std::isfinite(v)) {
        flush();
        previous = v;
        continue;
      }
      if (chart.wrap > 0.0) v -= chart.wrap * std::floor(v / chart.wrap);
      if (chart.wrap > 0.0 && std::isfinite(previous) && std::abs(v - previous) > 0.5 * chart.wrap) {
        // Across the wrap (359 -> 1 leaves by the top, 1 -> 359 by the bottom): to that edge at
        // the crossing, linear in the unwrapped value, and on from the other edge.
        const bool upward = v < previous;
        const double unwrapped = upward ? v + chart.wrap : v - chart.wrap;
        const double edge = upward ? chart.wrap : 0.0;
        const double t = (edge - previous) / (unwrapped - previous);
        const double x_cross = chart.x[i - 1] + t * (chart.x[i] - chart.x[i - 1]);
        add(x_cross, std::clamp(edge, a.y_min, a.y_max));
        flush();
        add(x_cross, std::clamp(chart.wrap - edge, a.y_min, a.y_max));
      }
      add(chart.x[i], v);
      previous = v;
    }
    flush();
  }
  s += "</svg>\n";
  return s;
}

}  // namespace attcal::report
