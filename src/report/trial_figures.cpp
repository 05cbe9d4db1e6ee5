// SPDX-License-Identifier: MIT
#include "attcal/report/trial_figures.hpp"

#include <cmath>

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

/// One chart of reduced series against seconds since the first epoch.
Figure chart(const Kind& kind, std::string y_label, std::span<const double> x, const std::vector<std::vector<double>>& y,
             const std::vector<std::pair<std::string, std::string>>& legend, const std::string& x_label,
             double wrap = 0.0) {
  SvgChart c;
  c.title = kind.title;
  c.x_label = x_label;
  c.y_label = std::move(y_label);
  c.wrap = wrap;
  c.width = kWidth;
  const DisplaySeries d = reduce_for_display(x, y, static_cast<std::size_t>(kWidth));
  c.x = d.x;
  for (std::size_t k = 0; k < legend.size(); ++k) c.series.push_back({legend[k].first, legend[k].second, d.y[k]});
  return {kind.file, c.title, svg_line_chart(c)};
}

}  // namespace

std::vector<Figure> trial_figures(const calibration::Differences& differences) {
  if (differences.empty()) return {};
  const Time t0 = differences.front().time;
  std::vector<double> x;
  std::vector<std::vector<double>> heading(2), pitch(2), roll(2), diff(3);
  double unwrapped = std::nan("");
  for (const calibration::EpochDifference& d : differences) {
    x.push_back(seconds_between(d.time, t0));
    // GNSS heading continuous through north; the sensor's within 180 degrees of it.
    const double h = rad_to_deg(d.gnss.heading_rad);
    unwrapped = std::isfinite(unwrapped) ? unwrapped + rad_to_deg(wrap_pi(d.gnss.heading_rad - deg_to_rad(unwrapped))) : h;
    heading[0].push_back(unwrapped);
    heading[1].push_back(unwrapped + rad_to_deg(wrap_pi(d.sensor.heading_rad - deg_to_rad(unwrapped))));
    pitch[0].push_back(rad_to_deg(d.gnss.pitch_rad));
    pitch[1].push_back(rad_to_deg(d.sensor.pitch_rad));
    roll[0].push_back(rad_to_deg(d.gnss.roll_rad));
    roll[1].push_back(rad_to_deg(d.sensor.roll_rad));
    diff[0].push_back(rad_to_arcsec(d.heading_rad));
    diff[1].push_back(rad_to_arcsec(d.pitch_rad));
    diff[2].push_back(rad_to_arcsec(d.roll_rad));
  }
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
