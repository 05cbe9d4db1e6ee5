// SPDX-License-Identifier: MIT
#include "attcal/report/trial_figures.hpp"

#include <cmath>
#include <span>
#include <vector>

#include "attcal/core/angle.hpp"
#include "attcal/report/display_series.hpp"
#include "attcal/report/svg_chart.hpp"
#include "attcal/time/time.hpp"

namespace attcal::report {
namespace {

constexpr const char* kGnss = "#1f77b4";
constexpr const char* kSensor = "#d62728";
constexpr double kWidth = 800.0;

// The figures: file and title, in report.md's order.
struct Kind {
  const char* file;
  const char* title;
};
constexpr Kind kHeading{"heading.svg", "Heading, GNSS and sensor (paper Fig. 5)"};
constexpr Kind kPitch{"pitch.svg", "Pitch, GNSS and sensor (paper Fig. 7)"};
constexpr Kind kRoll{"roll.svg", "Roll, GNSS and sensor (paper Fig. 6)"};
constexpr Kind kDifferences{"differences.svg", "Sensor - GNSS"};
constexpr Kind kFigures[] = {kHeading, kPitch, kRoll, kDifferences};

/// One chart of reduced series against seconds since the first epoch, the series formed one at a
/// time by `fill` (display_series.hpp).
Figure chart(const Kind& kind, std::string y_label, std::span<const double> x, const ColumnFill& fill,
             const std::vector<std::pair<std::string, std::string>>& legend, const std::string& x_label,
             double wrap = 0.0) {
  SvgChart c;
  c.title = kind.title;
  c.x_label = x_label;
  c.y_label = std::move(y_label);
  c.wrap = wrap;
  c.width = kWidth;
  const DisplaySeries d = reduce_for_display(x, legend.size(), fill, static_cast<std::size_t>(kWidth));
  c.x = d.x;
  for (std::size_t k = 0; k < legend.size(); ++k) c.series.push_back({legend[k].first, legend[k].second, d.y[k]});
  return {kind.file, c.title, svg_line_chart(c)};
}

}  // namespace

std::vector<Figure> trial_figures(const calibration::Differences& differences) {
  if (differences.empty()) return {};
  const Time t0 = differences.front().time;
  const std::size_t n = differences.size();
  std::vector<double> x(n), unwrapped(n);
  // The GNSS heading continuous through north (the sensor's is drawn within 180 degrees of it).
  double last = std::nan("");
  for (std::size_t i = 0; i < n; ++i) {
    const calibration::EpochDifference d = differences[i];
    x[i] = seconds_between(d.time, t0);
    const double h = rad_to_deg(d.gnss.heading_rad);
    last = std::isfinite(last) ? last + rad_to_deg(wrap_pi(d.gnss.heading_rad - deg_to_rad(last))) : h;
    unwrapped[i] = last;
  }
  // Each chart's series, one at a time.
  const auto column = [&](auto value) {
    return [&differences, n, value](std::size_t s, std::span<double> out) {
      for (std::size_t i = 0; i < n; ++i) out[i] = value(s, i, differences[i]);
    };
  };
  const auto heading = column([&](std::size_t s, std::size_t i, const calibration::EpochDifference& d) {
    return s == 0 ? unwrapped[i] : unwrapped[i] + rad_to_deg(wrap_pi(d.sensor.heading_rad - deg_to_rad(unwrapped[i])));
  });
  const auto pitch = column([](std::size_t s, std::size_t, const calibration::EpochDifference& d) {
    return rad_to_deg(s == 0 ? d.gnss.pitch_rad : d.sensor.pitch_rad);
  });
  const auto roll = column([](std::size_t s, std::size_t, const calibration::EpochDifference& d) {
    return rad_to_deg(s == 0 ? d.gnss.roll_rad : d.sensor.roll_rad);
  });
  const auto diff = column([](std::size_t s, std::size_t, const calibration::EpochDifference& d) {
    return rad_to_arcsec(s == 0 ? d.heading_rad : s == 1 ? d.pitch_rad : d.roll_rad);
  });
  const std::string x_label = "seconds from " + format_iso(t0) + " GPST";
  const std::vector<std::pair<std::string, std::string>> two{{"GNSS", kGnss}, {"sensor", kSensor}};
  return {chart(kHeading, "heading, deg", x, heading, two, x_label, 360.0),
          chart(kPitch, "pitch, deg (bow up)", x, pitch, two, x_label),
          chart(kRoll, "roll, deg (starboard down)", x, roll, two, x_label),
          chart(kDifferences, "arc seconds", x, diff, {{"heading", kGnss}, {"pitch", "#2ca02c"}, {"roll", kSensor}},
                x_label)};
}

std::string figures_markdown(const calibration::Differences& differences, const std::string& dir) {
  if (differences.empty()) return {};
  std::string md = "## Figures\n\n";
  for (const Kind& k : kFigures) md += std::string("![") + k.title + "](" + dir + "/" + k.file + ")\n\n";
  return md;
}

}  // namespace attcal::report
