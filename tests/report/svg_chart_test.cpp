// SPDX-License-Identifier: MIT
// The SVG line charts of report.md (svg_chart.hpp), read back: every polyline vertex maps back
// through the axes to a data point of its series within the printed 0.1 px; NaN and the wrap
// of a heading series break the line where they should and nowhere else; the axes span the
// data; texts are escaped.
#include "attcal/report/svg_chart.hpp"

#include "attcal/core/angle.hpp"
#include "attcal/report/trial_figures.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace attcal::report {
namespace {

struct Polyline {
  std::string stroke;
  std::vector<std::pair<double, double>> points;  // canvas px
};

std::vector<Polyline> polylines(const std::string& svg) {
  std::vector<Polyline> out;
  const std::regex re("<polyline fill=\"none\" stroke=\"([^\"]*)\" stroke-width=\"1\" points=\"([^\"]*)\"/>");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), re); it != std::sregex_iterator(); ++it) {
    Polyline p{(*it)[1], {}};
    std::istringstream in((*it)[2].str());
    std::string pair;
    while (in >> pair) {
      const auto comma = pair.find(',');
      p.points.emplace_back(std::stod(pair.substr(0, comma)), std::stod(pair.substr(comma + 1)));
    }
    out.push_back(p);
  }
  return out;
}

TEST(SvgChart, VerticesAreTheDataPoints) {
  SvgChart c;
  c.title = "Pitch";
  for (int i = 0; i <= 100; ++i) c.x.push_back(10.0 + 2.0 * i);
  SvgSeries a{"GNSS", "#1f77b4", {}}, b{"sensor", "#d62728", {}};
  for (double x : c.x) {
    a.y.push_back(3.0 * std::sin(x / 17.0));
    b.y.push_back(3.0 * std::sin(x / 17.0) + 0.4);
  }
  c.series = {a, b};
  const SvgAxes ax = svg_axes(c);
  EXPECT_EQ(ax.x_min, 10.0);
  EXPECT_EQ(ax.x_max, 210.0);
  double lo = 1e9, hi = -1e9;
  for (const SvgSeries& s : c.series)
    for (double v : s.y) lo = std::min(lo, v), hi = std::max(hi, v);
  EXPECT_NEAR(ax.y_min, lo - 0.05 * (hi - lo), 1e-12);
  EXPECT_NEAR(ax.y_max, hi + 0.05 * (hi - lo), 1e-12);
  const std::vector<Polyline> lines = polylines(svg_line_chart(c));
  ASSERT_EQ(lines.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(lines[k].stroke, c.series[k].colour);
    ASSERT_EQ(lines[k].points.size(), c.x.size());
    for (std::size_t i = 0; i < c.x.size(); ++i) {
      EXPECT_NEAR(lines[k].points[i].first, ax.px(c.x[i]), 0.05 + 1e-9);
      EXPECT_NEAR(lines[k].points[i].second, ax.py(c.series[k].y[i]), 0.05 + 1e-9);
      // Inside the plot area.
      EXPECT_GE(lines[k].points[i].first, ax.left - 0.05);
      EXPECT_LE(lines[k].points[i].first, ax.right + 0.05);
      EXPECT_GE(lines[k].points[i].second, ax.top - 0.05);
      EXPECT_LE(lines[k].points[i].second, ax.bottom + 0.05);
    }
  }
}

TEST(SvgChart, NanBreaksTheLine) {
  SvgChart c;
  c.x = {0, 1, 2, 3, 4, 5};
  c.series = {{"s", "black", {1, 2, NAN, 4, 5, NAN}}};
  const std::vector<Polyline> lines = polylines(svg_line_chart(c));
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0].points.size(), 2u);
  EXPECT_EQ(lines[1].points.size(), 2u);
}

TEST(SvgChart, HeadingWrapsAtTheEdges) {
  // 350 -> 356 -> 2 -> 8 (through north, 6 degrees a step) and back down to 354.
  SvgChart c;
  c.wrap = 360.0;
  c.x = {0, 1, 2, 3, 4};
  c.series = {{"h", "black", {350, 356, 362, 368, 354}}};  // 362, 368: the same as 2, 8
  const SvgAxes ax = svg_axes(c);
  EXPECT_LT(ax.y_min, 2.0);   // 2 and 8 are drawn as such,
  EXPECT_GT(ax.y_max, 356.0); // the axis spans them and 350 .. 356
  const std::vector<Polyline> lines = polylines(svg_line_chart(c));
  ASSERT_EQ(lines.size(), 3u);
  // Up through 360 between x = 1 and 2 at x = 1 + 4/6, on from 0 there.
  ASSERT_EQ(lines[0].points.size(), 3u);
  EXPECT_NEAR(lines[0].points[2].first, ax.px(1.0 + 4.0 / 6.0), 0.051);
  EXPECT_NEAR(lines[0].points[2].second, ax.py(std::min(360.0, ax.y_max)), 0.051);
  EXPECT_NEAR(lines[1].points[0].first, ax.px(1.0 + 4.0 / 6.0), 0.051);
  EXPECT_NEAR(lines[1].points[0].second, ax.py(std::max(0.0, ax.y_min)), 0.051);
  EXPECT_NEAR(lines[1].points[2].second, ax.py(8.0), 0.051);
  // Down through 0 between x = 3 and 4: 8 -> 354 is -14, crossing at 3 + 8/14.
  EXPECT_NEAR(lines[1].points[3].first, ax.px(3.0 + 8.0 / 14.0), 0.051);
  EXPECT_NEAR(lines[2].points[1].second, ax.py(354.0), 0.051);
}

TEST(SvgChart, TextsAreEscaped) {
  SvgChart c;
  c.title = "a < b & c";
  c.x = {0, 1};
  c.series = {{"\"q\"", "red", {0, 1}}};
  const std::string svg = svg_line_chart(c);
  EXPECT_NE(svg.find("a &lt; b &amp; c"), std::string::npos);
  EXPECT_NE(svg.find("&quot;q&quot;"), std::string::npos);
  EXPECT_EQ(svg.find("a < b"), std::string::npos);
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
}

TEST(TrialFigures, FourChartsNamedAsTheReportLinksThem) {
  // A turn through north: GNSS heading 350 -> 10 degrees over 200 epochs, the sensor 0.3 degrees
  // ahead; pitch and roll small sinusoids.
  calibration::GnssSeries gnss;
  std::vector<calibration::ComparedEpoch> compared(200);
  for (std::size_t i = 0; i < compared.size(); ++i) {
    const double x = static_cast<double>(i);
    const double h = 350.0 + 0.1 * x;
    gnss.time.push_back(Time(0, TimeScale::gpst).plus_seconds(x));
    gnss.attitude.push_back({deg_to_rad(std::fmod(h, 360.0)), deg_to_rad(std::sin(0.1 * x)), deg_to_rad(2.0 * std::cos(0.1 * x))});
    compared[i] = {i, {deg_to_rad(std::fmod(h + 0.3, 360.0)), gnss.attitude[i].pitch_rad, gnss.attitude[i].roll_rad}};
  }
  const calibration::Differences d(gnss, compared);
  const std::vector<Figure> figures = trial_figures(d);
  ASSERT_EQ(figures.size(), 4u);
  const std::string md = figures_markdown(d, "figures");
  for (const Figure& f : figures) {
    EXPECT_NE(md.find("](figures/" + f.file + ")"), std::string::npos) << f.file;
    EXPECT_NE(md.find("![" + f.caption + "]"), std::string::npos) << f.caption;
  }
  // Heading: each series crosses north once, two lines each; the others one line a series.
  EXPECT_EQ(figures[0].file, "heading.svg");
  EXPECT_EQ(polylines(figures[0].svg).size(), 4u);
  EXPECT_EQ(polylines(figures[1].svg).size(), 2u);
  EXPECT_EQ(polylines(figures[3].svg).size(), 3u);
  EXPECT_TRUE(trial_figures({}).empty());
  EXPECT_TRUE(figures_markdown({}, "figures").empty());
}

}  // namespace
}  // namespace attcal::report
