// SPDX-License-Identifier: MIT
#include "attcal/report/html_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iterator>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "attcal/core/angle.hpp"
#include "attcal/core/version.hpp"
#include "attcal/report/display_series.hpp"
#include "attcal/report/histogram.hpp"
#include "html_writer.hpp"

namespace attcal::report {
namespace {

using html::clock_s;
using html::embeddable;
using html::escape;
using html::pointer;
using html::rounded_array;
using html::series_json;
using html::unwrapped_heading_deg;
using html::Unit;
using html::value;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The page's series are reduced one at a time (display_series.hpp), each formed from the
// compared epochs as it is wanted: a day's epochs are never held as a dozen whole columns.
nlohmann::json page_data(const HtmlReportInput& in) {
  const calibration::Differences& d = in.differences;
  const std::size_t n = d.size();
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) x[i] = clock_s(d[i].time);
  const std::vector<double> heading = unwrapped_heading_deg(d);
  const auto attitude = [&](std::size_t s, std::span<double> column) {
    for (std::size_t i = 0; i < n; ++i) {
      switch (s) {
        case 0: column[i] = heading[i]; break;
        case 1: column[i] = heading[i] + rad_to_deg(d[i].heading_rad); break;
        case 2: column[i] = rad_to_deg(d[i].gnss.pitch_rad); break;
        case 3: column[i] = rad_to_deg(d[i].sensor.pitch_rad); break;
        case 4: column[i] = rad_to_deg(d[i].gnss.roll_rad); break;
        default: column[i] = rad_to_deg(d[i].sensor.roll_rad); break;
      }
    }
  };
  // Differences (0-2), then the GNSS standard deviations of each compared epoch (3-5, NaN where
  // not solved): both sequences are in time order.
  const auto difference = [&](std::size_t s, std::span<double> column) {
    if (s < 3) {
      for (std::size_t i = 0; i < n; ++i) {
        column[i] = rad_to_arcsec(s == 0 ? d[i].heading_rad : s == 1 ? d[i].pitch_rad : d[i].roll_rad);
      }
      return;
    }
    std::size_t g = 0;
    for (std::size_t i = 0; i < n; ++i) {
      while (g < in.solved.size() && in.solved.time[g].ns() < d[i].time.ns()) ++g;
      column[i] = g < in.solved.size() && in.solved.time[g] == d[i].time
                      ? rad_to_arcsec(in.solved_sd_rad[g][static_cast<int>(s - 3)])
                      : kNaN;
    }
  };
  const auto track = [&](std::size_t s, std::span<double> column) {
    for (std::size_t i = 0; i < n; ++i) {
      column[i] = s == 0 ? in.track[i].lat_deg : s == 1 ? in.track[i].lon_deg : rad_to_arcsec(d[i].heading_rad);
    }
  };
  std::vector<double> px(in.solved.size());
  for (std::size_t k = 0; k < px.size(); ++k) px[k] = clock_s(in.solved.time[k]);
  const auto precision = [&](std::size_t s, std::span<double> column) {
    for (std::size_t k = 0; k < px.size(); ++k) column[k] = rad_to_arcsec(in.solved_sd_rad[k][static_cast<int>(s)]);
  };

  nlohmann::json j;
  j["summary"] = in.summary;
  j["display_buckets"] = kDisplayBuckets;
  j["attitude"] = series_json(reduce_for_display(x, 6, attitude), {{"gnss_heading", 1e-7}, {"sensor_heading", 1e-7},
                                                                   {"gnss_pitch", 1e-7}, {"sensor_pitch", 1e-7},
                                                                   {"gnss_roll", 1e-7}, {"sensor_roll", 1e-7}});
  j["differences"] = series_json(reduce_for_display(x, 6, difference),
                                 {{"heading", 1e-3}, {"pitch", 1e-3}, {"roll", 1e-3}, {"sigma_heading", 1e-3},
                                  {"sigma_pitch", 1e-3}, {"sigma_roll", 1e-3}});
  j["precision"] = series_json(reduce_for_display(px, 3, precision), {{"heading", 1e-3}, {"pitch", 1e-3}, {"roll", 1e-3}});
  j["track"] = series_json(mean_per_bucket(x, 3, track), {{"lat", 1e-9}, {"lon", 1e-9}, {"heading_difference", 1e-3}});
  const char* angles[3] = {"heading", "pitch", "roll"};
  std::vector<double> column(n);
  for (std::size_t a = 0; a < 3; ++a) {
    difference(a, column);
    const Histogram h = histogram(column);
    j["histograms"][angles[a]] = {{"edges", rounded_array(h.edges, 1e-6)}, {"counts", h.counts}};
  }
  return j;
}

std::string span_text(const DataSpan& s) {
  if (s.count == 0) {
    return fmt::format("<td class=\"num\">{}</td><td>&ndash;</td><td>&ndash;</td><td class=\"num\">&ndash;</td>", s.count);
  }
  return fmt::format("<td class=\"num\">{}</td><td class=\"time\">{}</td><td class=\"time\">{}</td><td class=\"num\">"
                     "{:.1f} s</td>",
                     s.count, html::time_text(s.first), html::time_text(s.last), seconds_between(s.last, s.first));
}

std::string_view gnss_format(io::GnssFormat f) {
  switch (f) {
    case io::GnssFormat::rtklib_pos: return "RTKLIB .pos";
    case io::GnssFormat::nmea: return "NMEA GGA/GST";
    case io::GnssFormat::csv: return "CSV";
    case io::GnssFormat::rinex: return "RINEX observations";
  }
  return "";
}

std::string_view sensor_format(io::SensorLogFormat f) {
  switch (f) {
    case io::SensorLogFormat::nmea: return "NMEA";
    case io::SensorLogFormat::tss1: return "TSS1";
    case io::SensorLogFormat::csv: return "CSV";
  }
  return "";
}

// Plan view of the antennas in the BF frame (x starboard to the right, y forward up), metres.
std::string geometry_svg(const io::Survey& survey) {
  double lo_x = 0.0, hi_x = 0.0, lo_y = 0.0, hi_y = 0.0;
  for (const io::SurveyAntenna& a : survey.antennas) {
    lo_x = std::min(lo_x, a.xyz_m.x());
    hi_x = std::max(hi_x, a.xyz_m.x());
    lo_y = std::min(lo_y, a.xyz_m.y());
    hi_y = std::max(hi_y, a.xyz_m.y());
  }
  const double size = 240.0, margin = 40.0;
  const double extent = std::max({hi_x - lo_x, hi_y - lo_y, 1.0});
  const double scale = (size - 2.0 * margin) / extent;
  const double cx = 0.5 * (lo_x + hi_x), cy = 0.5 * (lo_y + hi_y);
  auto px = [&](double x) { return size / 2.0 + (x - cx) * scale; };
  auto py = [&](double y) { return size / 2.0 - (y - cy) * scale; };
  fmt::memory_buffer out;
  auto o = std::back_inserter(out);
  fmt::format_to(o,
                 "<svg id=\"geometry\" viewBox=\"0 0 {0} {1}\" width=\"{0}\" height=\"{1}\" role=\"img\" "
                 "aria-label=\"Antennas in the body frame, plan view\">\n"
                 "<text x=\"12\" y=\"{2}\" class=\"axis-label\">&#8593; y forward &#160; &#8594; x starboard</text>\n",
                 size, size + 16.0, size + 6.0);
  const Eigen::Vector3d& origin = survey.antennas.front().xyz_m;
  for (std::size_t i = 1; i < survey.antennas.size(); ++i) {
    const Eigen::Vector3d& p = survey.antennas[i].xyz_m;
    fmt::format_to(o, "<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" class=\"baseline\"/>\n", px(origin.x()),
                   py(origin.y()), px(p.x()), py(p.y()));
  }
  for (const io::SurveyAntenna& a : survey.antennas) {
    fmt::format_to(o,
                   "<circle cx=\"{0:.1f}\" cy=\"{1:.1f}\" r=\"6\" class=\"antenna\"/><text x=\"{0:.1f}\" y=\"{2:.1f}\" "
                   "class=\"antenna-label\">{3}</text>\n",
                   px(a.xyz_m.x()), py(a.xyz_m.y()), py(a.xyz_m.y()) + 20.0, escape(a.name));
  }
  fmt::format_to(o, "</svg>");
  return fmt::to_string(out);
}

std::string trial_section(const HtmlReportInput& in) {
  const io::Survey& sv = in.survey;
  fmt::memory_buffer out;
  auto o = std::back_inserter(out);
  fmt::format_to(o,
                 "<section id=\"trial\"><h2>The trial</h2>\n<div class=\"grid geometry\"><figure class=\"plan\">{}"
                 "<figcaption>Antennas in the body frame, plan view.</figcaption></figure>\n<div><h3>Antenna "
                 "geometry</h3><table id=\"antennas\" class=\"data\"><thead><tr><th>antenna</th><th class=\"num\">x "
                 "stbd</th><th class=\"num\">y fwd</th><th class=\"num\">z up</th><th class=\"num\">baseline to "
                 "{}</th></tr></thead><tbody>\n",
                 geometry_svg(sv), escape(sv.antennas.front().name));
  for (const io::SurveyAntenna& a : sv.antennas) {
    fmt::format_to(o,
                   "<tr><th scope=\"row\">{}</th><td class=\"num\">{:.4f} m</td><td class=\"num\">{:.4f} m</td><td "
                   "class=\"num\">{:.4f} m</td><td class=\"num\">{:.3f} m</td></tr>\n",
                   escape(a.name), a.xyz_m.x(), a.xyz_m.y(), a.xyz_m.z(), (a.xyz_m - sv.antennas.front().xyz_m).norm());
  }
  fmt::format_to(o, "</tbody></table><p class=\"note\">Body frame: x starboard, y forward, z up, origin at {}; each "
                    "coordinate surveyed to {:g} mm (1&sigma;).</p>\n",
                 escape(sv.antennas.front().name), sv.sigma_m * 1e3);
  fmt::format_to(o, "<h3>Settings</h3><table id=\"settings\" class=\"data kv\"><tbody>\n");
  auto row = [&](std::string_view k, const std::string& v) {
    fmt::format_to(o, "<tr><th scope=\"row\">{}</th><td>{}</td></tr>\n", k, v);
  };
  row("survey file", "<code>" + escape(sv.path) + "</code>");
  if (sv.gnss.format == io::GnssFormat::rinex) {
    row("GNSS baselines",
        fmt::format("{}: carrier-phase baselines from antenna 1 in one filter ({}, elevation mask {:g}&deg;, systems {}), "
                    "LAMBDA ratio {:g}{}, {}, their joint covariance; minimum quality {}",
                    gnss_format(sv.gnss.format),
                    io::motion_description(sv.gnss.kinematic, sv.gnss.static_start_s),
                    sv.gnss.elevation_mask_deg,
                    escape(sv.gnss.systems), sv.gnss.ratio_threshold,
                    sv.gnss.rigid_body ? " and the rigid-body test" : "",
                    sv.gnss.hold_ambiguities ? "fix-and-hold" : "continuous", to_string(sv.gnss.min_quality)));
  } else {
    row("GNSS positions", fmt::format("{}, minimum quality {}, {} baseline covariance, epochs matched within {:g} ms",
                                      gnss_format(sv.gnss.format), to_string(sv.gnss.min_quality),
                                      sv.gnss.covariance == io::BaselineCovariance::correlated ? "correlated" : "independent",
                                      sv.gnss.max_time_offset_s * 1e3));
  }
  if (sv.sensor) {
    const io::SensorSection& s = *sv.sensor;
    row("attitude sensor", fmt::format("{} ({}, stamps in {})", html::file(s.file, sv.dir), sensor_format(s.format),
                                       s.time_scale == TimeScale::gpst ? "GPST" : "UTC"));
    row("sensor timing", fmt::format("known latency {:g} s subtracted; no interpolation across gaps over {:g} s",
                                     s.latency_s, s.max_gap_s));
    row("sensor convention", fmt::format("roll {}{}{}{}{}", s.roll_definition == io::SensorRoll::tss ? "TSS" : "Euler",
                                         s.flip_heading ? ", heading sign flipped" : "",
                                         s.flip_pitch ? ", pitch sign flipped" : "", s.flip_roll ? ", roll sign flipped" : "",
                                         s.heading_offset_deg != 0.0 ? fmt::format(", heading offset {:g}&deg;", s.heading_offset_deg)
                                                                     : std::string()));
    row("nominal accuracy", fmt::format("heading {}, pitch {}, roll {}", html::dms(in.comparison.heading.nominal_rad),
                                        html::dms(in.comparison.pitch.nominal_rad), html::dms(in.comparison.roll.nominal_rad)));
  }
  fmt::format_to(o, "</tbody></table></div></div>\n");
  fmt::format_to(o,
                 "<h3>Data spans</h3><table id=\"spans\" class=\"data\"><thead><tr><th>input</th><th>file</th>"
                 "<th class=\"num\">items</th><th>first</th><th>last</th><th class=\"num\">span</th></tr></thead>"
                 "<tbody>\n");
  for (const DataSpan& s : in.spans) {
    fmt::format_to(o, "<tr><th scope=\"row\">{}</th><td>{}</td>{}</tr>\n", escape(s.what), html::file(s.file, sv.dir),
                   span_text(s));
  }
  fmt::format_to(o, "</tbody></table></section>\n");
  return fmt::to_string(out);
}

std::string verdict_section(const HtmlReportInput& in) {
  const nlohmann::json& s = in.summary;
  fmt::memory_buffer out;
  auto o = std::back_inserter(out);
  fmt::format_to(o, "<section id=\"verdict\"><h2>Verdict</h2><div class=\"cards\">\n");
  const calibration::AngleComparison* rows[3] = {&in.comparison.pitch, &in.comparison.roll, &in.comparison.heading};
  for (int a = 0; a < 3; ++a) {
    const std::string_view angle = html::kTableOrder[a];
    const bool compared = html::number(s, pointer({"sensor_minus_gnss_arcsec", angle, "n"})) > 0;
    const bool pass = compared && s.contains("nominal_pass") && s["nominal_pass"].value(std::string(angle), false);
    fmt::format_to(o,
                   "<div class=\"card {}\"><div class=\"card-title\">{}</div><div class=\"badge\">{}</div>"
                   "<dl><dt>RMSE as installed</dt><dd>{}</dd><dt>nominal accuracy</dt><dd>{}</dd>"
                   "<dt>std after correction</dt><dd>{}</dd></dl></div>\n",
                   compared ? (pass ? "pass" : "fail") : "none", angle,
                   compared ? value(s, pointer({"nominal_pass", angle}), Unit::verdict, "span") : std::string("not compared"),
                   value(s, pointer({"sensor_minus_gnss_arcsec", angle, "rmse"}), Unit::dms, "span"),
                   html::dms(rows[a]->nominal_rad),
                   value(s, pointer({"sensor_minus_gnss_arcsec", angle, "std"}), Unit::dms, "span"));
  }
  fmt::format_to(o, "</div>\n<p class=\"facts\">{} of {} GNSS epochs compared with the sensor. Verdict: the RMSE of "
                    "sensor &minus; GNSS against the sensor's nominal accuracy.</p></section>\n",
                 value(s, "/epochs/compared", Unit::count, "span"), value(s, "/epochs/gnss", Unit::count, "span"));

  fmt::format_to(o,
                 "<section id=\"correction\"><h2>Correction to enter</h2>\n<p>Add these to the sensor's readings "
                 "(<code>correction_arcsec</code> in summary.json; <code>attcal correct</code> applies them to a "
                 "log). Each is minus the mean difference, with its uncertainty: the random part from the "
                 "effective number of independent epochs and the systematic part of the body-frame survey.</p>\n"
                 "<table id=\"correction-table\" class=\"data correction\"><thead><tr><th></th><th class=\"num\">"
                 "correction</th><th class=\"num\">arc seconds</th><th class=\"num\">degrees</th><th class=\"num\">"
                 "uncertainty (1<span class=\"lc\">&sigma;</span>)</th><th class=\"num\">95 % interval</th></tr></thead><tbody>\n");
  for (std::string_view angle : html::kTableOrder) {
    const double c = html::number(s, pointer({"correction_arcsec", angle}));
    fmt::format_to(o, "<tr><th scope=\"row\">{}</th>{}<td class=\"num\">{}</td><td class=\"num\">{}</td>{}"
                      "<td class=\"num\">{} to {}</td></tr>\n",
                   angle, value(s, pointer({"correction_arcsec", angle}), Unit::dms, "td", "num strong"),
                   std::isfinite(c) ? fmt::format("{:+.2f}\"", c) : std::string("&ndash;"),
                   std::isfinite(c) ? fmt::format("{:+.6f}&deg;", c / 3600.0) : std::string("&ndash;"),
                   value(s, pointer({"correction_uncertainty_arcsec", angle, "combined"}), Unit::dms, "td", "num"),
                   value(s, pointer({"correction_uncertainty_arcsec", angle, "ci95", "0"}), Unit::dms, "span"),
                   value(s, pointer({"correction_uncertainty_arcsec", angle, "ci95", "1"}), Unit::dms, "span"));
  }
  fmt::format_to(o,
                 "</tbody></table>\n<p class=\"note\">Acquisition software that takes the sensor's mounting as a "
                 "rotation rather than as offsets per angle: see <a href=\"#misalignment\">mounting misalignment</a>, "
                 "the angles the sensor reads at level attitude (heading clockwise positive, pitch bow up, roll "
                 "starboard down). Check the sign convention of the software's entry before entering either.</p>"
                 "</section>\n");
  return fmt::to_string(out);
}

// A figure with one chart container; the page script draws into it.
std::string chart(std::string_view id, std::string_view caption, std::string_view cls = "chart") {
  return fmt::format("<figure><figcaption>{}</figcaption><div class=\"{}\" id=\"chart-{}\"></div></figure>\n", caption, cls,
                     id);
}

std::string figure_sections(const HtmlReportInput& in) {
  fmt::memory_buffer out;
  auto o = std::back_inserter(out);
  const std::size_t n = in.differences.size();
  const std::string reduced =
      n > kDisplayBuckets
          ? fmt::format(" The {} compared epochs are drawn as the minimum and maximum of each of {} intervals of "
                        "time (each narrower than a screen pixel); every statistic uses all of them.",
                        n, kDisplayBuckets)
          : std::string();
  fmt::format_to(o,
                 "<section id=\"attitude\"><h2>Attitude over the trial</h2>\n<p>The GNSS attitude (computed) and "
                 "the sensor's (observed) at the compared epochs, as in the paper's Figures 5 to 7. Drag across a "
                 "chart to zoom in time (all time charts follow), double-click to zoom out.{}</p>\n{}{}{}</section>\n",
                 reduced, chart("attitude-heading", "Heading, degrees (clockwise from north)"),
                 chart("attitude-pitch", "Pitch, degrees (bow up)"), chart("attitude-roll", "Roll, degrees (starboard down)"));
  fmt::format_to(o,
                 "<section id=\"differences\"><h2>Differences over time</h2>\n<p>Sensor &minus; GNSS in arc seconds. "
                 "The shaded band is the mean difference &plusmn;1&sigma; of the GNSS attitude at each epoch: with a "
                 "perfect sensor about 68 % of the differences would fall inside it.</p>\n{}{}{}</section>\n",
                 chart("difference-heading", "Heading difference"), chart("difference-pitch", "Pitch difference"),
                 chart("difference-roll", "Roll difference"));
  fmt::format_to(o,
                 "<section id=\"histograms\"><h2>Distribution of the differences</h2>\n<p>Histograms of sensor "
                 "&minus; GNSS over every compared epoch (Freedman&ndash;Diaconis bins), arc seconds; the red curve is "
                 "the normal density of the same mean and standard deviation.</p>\n<div class=\"grid three\">{}{}{}</div></section>\n",
                 chart("histogram-pitch", "Pitch"), chart("histogram-roll", "Roll"), chart("histogram-heading", "Heading"));
  fmt::format_to(o,
                 "<section id=\"precision\"><h2>GNSS precision over time</h2>\n<p>The a-priori standard deviation of "
                 "each solved epoch's attitude, arc seconds: the statistics of Table 2.</p>\n{}</section>\n",
                 chart("precision", "Standard deviation of the GNSS attitude"));
  fmt::format_to(o,
                 "<section id=\"track\"><h2>Track</h2>\n<p>Antenna 1 at the compared epochs in latitude and longitude "
                 "(equal scales in metres), coloured by the heading difference sensor &minus; GNSS about its mean.{}"
                 "</p>\n{}</section>\n",
                 n > kDisplayBuckets ? " Each point is the mean of an interval of time, as for the charts above." : "",
                 chart("track", "Track of antenna 1, coloured by the heading difference", "chart track"));
  return fmt::to_string(out);
}

std::string time_span_text(const DataSpan& epochs) {
  if (epochs.count == 0) return "no GNSS epochs";
  const std::string first = format_iso(epochs.first, 0), last = format_iso(epochs.last, 0);
  return fmt::format("{} {} &ndash; {}{} GPST", first.substr(0, 10), first.substr(11),
                     last.substr(0, 10) == first.substr(0, 10) ? "" : last.substr(0, 10) + " ", last.substr(11));
}

}  // namespace

std::string report_html(const HtmlReportInput& in, const ReportAssets& assets) {
  if (in.track.size() != in.differences.size()) {
    throw std::invalid_argument("report_html: one track point per compared epoch is needed");
  }
  fmt::memory_buffer out;
  auto o = std::back_inserter(out);
  const std::string survey_name = escape(std::filesystem::path(in.survey.path).filename().string());
  fmt::format_to(o,
                 "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<meta name=\"viewport\" "
                 "content=\"width=device-width, initial-scale=1\">\n<meta name=\"generator\" content=\"{}\">\n"
                 "<link rel=\"icon\" href=\"data:,\">\n"
                 "<title>attcal field check &mdash; {}</title>\n<style>\n{}\n</style>\n<style>\n{}\n</style>\n</head>\n"
                 "<body>\n<header class=\"masthead\"><div class=\"inner\"><div class=\"brand\">attcal field check"
                 "</div><h1>Attitude sensor against multi-antenna GNSS</h1><p class=\"meta\"><code>{}</code> &middot; "
                 "{} &middot; {} antennas</p></div></header>\n",
                 escape(version_line()), survey_name, assets.chart_style, assets.page_style, escape(in.survey.path),
                 time_span_text(in.epochs), in.survey.antennas.size());
  fmt::format_to(o,
                 "<nav class=\"toc\"><div class=\"inner\"><a href=\"#verdict\">Verdict</a><a href=\"#correction\">"
                 "Correction</a><a href=\"#trial\">Trial</a><a href=\"#tables\">Tables</a><a href=\"#attitude\">"
                 "Attitude</a><a href=\"#differences\">Differences</a><a href=\"#histograms\">Histograms</a><a "
                 "href=\"#precision\">Precision</a><a href=\"#track\">Track</a><a href=\"#latency\">Latency</a><a "
                 "href=\"#misalignment\">Misalignment</a><a href=\"#uncertainty\">Uncertainty</a><a href=\"#bins\">"
                 "Diagnostics</a><a href=\"#soundings\">Soundings</a><a href=\"#accounting\">Accounting</a></div>"
                 "</nav>\n<main class=\"inner\">\n<noscript><p class=\"warning\">The figures need JavaScript; the "
                 "tables are complete without it.</p></noscript>\n");
  fmt::format_to(o, "{}{}{}{}", verdict_section(in), trial_section(in), html::tables_section(in.summary, in.comparison),
                 figure_sections(in));
  fmt::format_to(o, "{}{}{}{}{}{}", html::latency_section(in.summary), html::misalignment_section(in.summary),
                 html::uncertainty_section(in.summary), html::error_bins_section(in.summary),
                 html::soundings_section(in.summary), html::accounting_section(in.summary, in.survey.dir));
  fmt::format_to(o,
                 "</main>\n<footer><div class=\"inner\">Written by {} with uPlot (MIT licence) embedded; the "
                 "numbers of every table are those of summary.json. Times GPST.</div></footer>\n"
                 "<script type=\"application/json\" id=\"attcal-data\">{}</script>\n<!-- uPlot, embedded under its "
                 "licence:\n{}-->\n<script>\n{}\n</script>\n<script>\n{}\n</script>\n</body>\n</html>\n",
                 escape(version_line()), embeddable(page_data(in)), assets.chart_licence, assets.chart_script,
                 assets.page_script);
  return fmt::to_string(out);
}

}  // namespace attcal::report
