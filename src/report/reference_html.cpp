// SPDX-License-Identifier: MIT
#include "attcal/report/reference_html.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <iterator>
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

using html::escape;
using html::pointer;
using html::Unit;
using html::value;
using Out = std::back_insert_iterator<fmt::memory_buffer>;

constexpr const char* kAngles[3] = {"heading", "pitch", "roll"};
constexpr const char* kDifference = "sensor_minus_reference_arcsec";

int angle_index(std::string_view a) { return a == "heading" ? 0 : a == "pitch" ? 1 : 2; }

const nlohmann::json& member(const nlohmann::json& j, std::string_view key) {
  static const nlohmann::json null;
  const auto it = j.find(key);
  return it == j.end() ? null : *it;
}

std::string why_not(const nlohmann::json& s, std::string_view angle) {
  const nlohmann::json& w = member(member(member(s, "angles"), "not_compared"), angle);
  return w.is_string() ? w.get<std::string>() : std::string();
}

// The series the page script draws: the reference's angles in the gnss_* columns.
nlohmann::json page_data(const ReferenceHtmlInput& in) {
  const std::size_t n = in.differences.size();
  std::vector<double> x(n);
  std::vector<std::vector<double>> att(6, std::vector<double>(n)), diff(3, std::vector<double>(n));
  const std::vector<double> heading = html::unwrapped_heading_deg(in.differences);
  for (std::size_t i = 0; i < n; ++i) {
    const calibration::EpochDifference& d = in.differences[i];
    x[i] = html::clock_s(d.time);
    att[0][i] = heading[i];
    att[1][i] = heading[i] + rad_to_deg(d.heading_rad);
    att[2][i] = rad_to_deg(d.gnss.pitch_rad);
    att[3][i] = rad_to_deg(d.sensor.pitch_rad);
    att[4][i] = rad_to_deg(d.gnss.roll_rad);
    att[5][i] = rad_to_deg(d.sensor.roll_rad);
    diff[0][i] = rad_to_arcsec(d.heading_rad);
    diff[1][i] = rad_to_arcsec(d.pitch_rad);
    diff[2][i] = rad_to_arcsec(d.roll_rad);
  }
  nlohmann::json j;
  j["summary"] = in.summary;
  j["display_buckets"] = kDisplayBuckets;
  j["attitude"] = html::series_json(reduce_for_display(x, att), {{"gnss_heading", 1e-7}, {"sensor_heading", 1e-7},
                                                                 {"gnss_pitch", 1e-7}, {"sensor_pitch", 1e-7},
                                                                 {"gnss_roll", 1e-7}, {"sensor_roll", 1e-7}});
  j["differences"] =
      html::series_json(reduce_for_display(x, diff), {{"heading", 1e-3}, {"pitch", 1e-3}, {"roll", 1e-3}});
  j["histograms"] = nlohmann::json::object();
  for (int a = 0; a < 3; ++a) {
    if (!in.compared[a]) continue;
    const Histogram h = histogram(diff[a]);
    j["histograms"][kAngles[a]] = {{"edges", html::rounded_array(h.edges, 1e-6)}, {"counts", h.counts}};
  }
  return j;
}

std::string_view format_name(io::SensorLogFormat f) {
  switch (f) {
    case io::SensorLogFormat::nmea: return "NMEA";
    case io::SensorLogFormat::tss1: return "TSS1";
    case io::SensorLogFormat::csv: return "CSV";
  }
  return "";
}

std::string convention_text(const io::SensorSection& s) {
  return fmt::format("roll {}{}{}{}{}", s.roll_definition == io::SensorRoll::tss ? "TSS" : "Euler",
                     s.flip_heading ? ", heading sign flipped" : "", s.flip_pitch ? ", pitch sign flipped" : "",
                     s.flip_roll ? ", roll sign flipped" : "",
                     s.heading_offset_deg != 0.0 ? fmt::format(", heading offset {:g}&deg;", s.heading_offset_deg)
                                                 : std::string());
}

std::string verdict_section(const ReferenceHtmlInput& in) {
  const nlohmann::json& s = in.summary;
  fmt::memory_buffer out;
  auto o = std::back_inserter(out);
  fmt::format_to(o, "<section id=\"verdict\"><h2>Verdict</h2><div class=\"cards\">\n");
  const calibration::AngleComparison* rows[3] = {&in.comparison.heading, &in.comparison.pitch, &in.comparison.roll};
  for (std::string_view angle : html::kTableOrder) {
    const int a = angle_index(angle);
    if (!in.compared[a]) {
      fmt::format_to(o,
                     "<div class=\"card none\"><div class=\"card-title\">{}</div><div class=\"badge\">not compared"
                     "</div><dl><dt>why</dt><dd>{}</dd></dl></div>\n",
                     angle, escape(why_not(s, angle)));
      continue;
    }
    const bool pass = member(member(s, "nominal_pass"), angle) == true;
    fmt::format_to(o,
                   "<div class=\"card {}\"><div class=\"card-title\">{}</div><div class=\"badge\">{}</div>"
                   "<dl><dt>RMSE of the pair</dt><dd>{}</dd><dt>sensor's nominal accuracy</dt><dd>{}</dd>"
                   "<dt>std after correction</dt><dd>{}</dd></dl></div>\n",
                   pass ? "pass" : "fail", angle, value(s, pointer({"nominal_pass", angle}), Unit::verdict, "span"),
                   value(s, pointer({kDifference, angle, "rmse"}), Unit::dms, "span"), html::dms(rows[a]->nominal_rad),
                   value(s, pointer({kDifference, angle, "std"}), Unit::dms, "span"));
  }
  fmt::format_to(o,
                 "</div>\n<p class=\"facts\">{} of {} reference samples compared with the sensor. Verdict: the RMSE "
                 "of sensor &minus; reference against the sensor's nominal accuracy. The differences hold the "
                 "reference's errors as well as the sensor's: the verdict is that of the pair, of the sensor alone "
                 "only when the reference is the better instrument.</p></section>\n",
                 value(s, "/epochs/compared", Unit::count, "span"), value(s, "/epochs/reference", Unit::count, "span"));

  fmt::format_to(o,
                 "<section id=\"correction\"><h2>Correction to enter</h2>\n<p>Add these to the sensor's readings to "
                 "agree with the reference (<code>correction_arcsec</code> in summary.json; <code>attcal correct"
                 "</code> applies them to a log): minus the mean difference, with the random part of its "
                 "uncertainty from the effective number of independent epochs.</p>\n"
                 "<table id=\"correction-table\" class=\"data correction\"><thead><tr><th></th><th class=\"num\">"
                 "correction</th><th class=\"num\">arc seconds</th><th class=\"num\">degrees</th><th class=\"num\">"
                 "uncertainty (1<span class=\"lc\">&sigma;</span>)</th><th class=\"num\">95 % interval</th></tr>"
                 "</thead><tbody>\n");
  for (std::string_view angle : html::kTableOrder) {
    if (!in.compared[angle_index(angle)]) continue;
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
  fmt::format_to(o, "</tbody></table></section>\n");
  return fmt::to_string(out);
}

std::string span_row(const DataSpan& s, const std::string& dir) {
  const std::string cells =
      s.count == 0 ? std::string("<td class=\"num\">0</td><td>&ndash;</td><td>&ndash;</td><td class=\"num\">&ndash;</td>")
                   : fmt::format("<td class=\"num\">{}</td><td class=\"time\">{}</td><td class=\"time\">{}</td>"
                                 "<td class=\"num\">{:.1f} s</td>",
                                 s.count, html::time_text(s.first), html::time_text(s.last),
                                 seconds_between(s.last, s.first));
  return fmt::format("<tr><th scope=\"row\">{}</th><td>{}</td>{}</tr>\n", escape(s.what), html::file(s.file, dir), cells);
}

std::string comparison_section(const ReferenceHtmlInput& in) {
  const io::Survey& sv = in.survey;
  const io::SensorSection& sensor = *sv.sensor;
  const io::SensorSection& reference = sv.reference->source;
  fmt::memory_buffer out;
  auto o = std::back_inserter(out);
  fmt::format_to(o, "<section id=\"trial\"><h2>The comparison</h2>\n<table id=\"settings\" class=\"data kv\"><tbody>\n");
  auto row = [&](std::string_view k, const std::string& v) {
    fmt::format_to(o, "<tr><th scope=\"row\">{}</th><td>{}</td></tr>\n", k, v);
  };
  row("survey file", "<code>" + escape(sv.path) + "</code>");
  row("sensor", fmt::format("{} ({}, stamps in {}; known latency {:g} s subtracted; interpolated across gaps up to "
                            "{:g} s; {})",
                            html::file(sensor.file, sv.dir), format_name(sensor.format),
                            sensor.time_scale == TimeScale::gpst ? "GPST" : "UTC", sensor.latency_s, sensor.max_gap_s,
                            convention_text(sensor)));
  row("reference", fmt::format("{} ({}, stamps in {}; known latency {:g} s subtracted; {}); its samples are the "
                               "epochs",
                               html::file(reference.file, sv.dir), format_name(reference.format),
                               reference.time_scale == TimeScale::gpst ? "GPST" : "UTC", reference.latency_s,
                               convention_text(reference)));
  std::string angles;
  for (int a = 0; a < 3; ++a) {
    angles += fmt::format("{}{}", a ? "; " : "",
                          in.compared[a] ? fmt::format("<strong>{}</strong> compared", kAngles[a])
                                         : fmt::format("{} not: {}", kAngles[a], escape(why_not(in.summary, kAngles[a]))));
  }
  row("angles", angles);
  row("nominal accuracy (sensor)", fmt::format("heading {}, pitch {}, roll {}", html::dms(in.comparison.heading.nominal_rad),
                                               html::dms(in.comparison.pitch.nominal_rad),
                                               html::dms(in.comparison.roll.nominal_rad)));
  fmt::format_to(o,
                 "</tbody></table>\n<h3>Data spans</h3><table id=\"spans\" class=\"data\"><thead><tr><th>input</th>"
                 "<th>file</th><th class=\"num\">items</th><th>first</th><th>last</th><th class=\"num\">span</th>"
                 "</tr></thead><tbody>\n");
  for (const DataSpan& s : in.spans) fmt::format_to(o, "{}", span_row(s, sv.dir));
  fmt::format_to(o, "</tbody></table></section>\n");
  return fmt::to_string(out);
}

std::string table_section(const ReferenceHtmlInput& in) {
  const nlohmann::json& s = in.summary;
  fmt::memory_buffer out;
  auto o = std::back_inserter(out);
  fmt::format_to(o,
                 "<section id=\"tables\"><h2>Sensor minus reference</h2>\n<p class=\"note\">Population statistics "
                 "over the compared epochs (RMSE&sup2; = mean&sup2; + std&sup2;), at the configured latencies.</p>"
                 "<table id=\"table3\" class=\"data\"><thead><tr><th></th>");
  for (std::string_view a : html::kTableOrder) fmt::format_to(o, "<th class=\"num\">{}</th>", a);
  fmt::format_to(o, "</tr></thead><tbody>\n");
  auto row = [&](std::string_view label, std::string_view root, std::string_view leaf, Unit unit) {
    fmt::format_to(o, "<tr><th scope=\"row\">{}</th>", label);
    for (std::string_view a : html::kTableOrder) {
      if (!in.compared[angle_index(a)]) {
        fmt::format_to(o, "<td class=\"num\">&ndash;</td>");
      } else {
        fmt::format_to(o, "{}", value(s, leaf.empty() ? pointer({root, a}) : pointer({root, a, leaf}), unit, "td", "num"));
      }
    }
    fmt::format_to(o, "</tr>\n");
  };
  row("epochs", kDifference, "n", Unit::count);
  for (std::string_view stat : {"mean", "std", "min", "max"}) row(stat, kDifference, stat, Unit::dms);
  row("RMSE", kDifference, "rmse", Unit::dms);
  row("correction (add to the sensor)", "correction_arcsec", "", Unit::dms);
  const calibration::AngleComparison* rows[3] = {&in.comparison.heading, &in.comparison.pitch, &in.comparison.roll};
  fmt::format_to(o, "<tr><th scope=\"row\">sensor's nominal accuracy</th>");
  for (std::string_view a : html::kTableOrder) {
    fmt::format_to(o, "<td class=\"num\">{}</td>", html::dms(rows[angle_index(a)]->nominal_rad));
  }
  fmt::format_to(o, "</tr>\n<tr class=\"verdict\"><th scope=\"row\">verdict (RMSE &le; nominal)</th>");
  for (std::string_view a : html::kTableOrder) {
    const bool pass = member(member(s, "nominal_pass"), a) == true;
    fmt::format_to(o, "{}",
                   in.compared[angle_index(a)]
                       ? value(s, pointer({"nominal_pass", a}), Unit::verdict, "td", pass ? "num pass" : "num fail")
                       : std::string("<td class=\"num\">not compared</td>"));
  }
  fmt::format_to(o, "</tr>\n</tbody></table></section>\n");
  return fmt::to_string(out);
}

std::string chart(std::string_view id, std::string_view caption, std::string_view cls = "chart") {
  return fmt::format("<figure><figcaption>{}</figcaption><div class=\"{}\" id=\"chart-{}\"></div></figure>\n", caption, cls,
                     id);
}

std::string figure_sections(const ReferenceHtmlInput& in) {
  fmt::memory_buffer out;
  auto o = std::back_inserter(out);
  const char* units[3] = {"degrees (clockwise from north)", "degrees (bow up)", "degrees (starboard down)"};
  const std::size_t n = in.differences.size();
  fmt::format_to(o,
                 "<section id=\"attitude\"><h2>Attitude over the comparison</h2>\n<p>The reference's attitude and "
                 "the sensor's interpolated at the reference's samples. Drag across a chart to zoom in time (all "
                 "time charts follow), double-click to zoom out.{}</p>\n",
                 n > kDisplayBuckets ? fmt::format(" The {} compared epochs are drawn as the minimum and maximum of "
                                                   "each of {} intervals of time; every statistic uses all of them.",
                                                   n, kDisplayBuckets)
                                     : std::string());
  for (int a = 0; a < 3; ++a) {
    if (in.compared[a]) {
      const std::string caption = fmt::format("{}, {}", a == 0 ? "Heading" : a == 1 ? "Pitch" : "Roll", units[a]);
      fmt::format_to(o, "{}", chart(fmt::format("attitude-{}", kAngles[a]), caption));
    }
  }
  fmt::format_to(o,
                 "</section>\n<section id=\"differences\"><h2>Differences over time</h2>\n<p>Sensor &minus; "
                 "reference in arc seconds, with their mean. Steps or drifts point to a heading-, speed- or "
                 "time-dependent error of one of the two; oscillation with the ship's motion, to a latency.</p>\n");
  for (int a = 0; a < 3; ++a) {
    if (in.compared[a]) {
      fmt::format_to(o, "{}", chart(fmt::format("difference-{}", kAngles[a]), fmt::format("{} difference", kAngles[a])));
    }
  }
  fmt::format_to(o,
                 "</section>\n<section id=\"histograms\"><h2>Distribution of the differences</h2>\n<p>Histograms of "
                 "sensor &minus; reference over every compared epoch (Freedman&ndash;Diaconis bins), arc seconds; "
                 "the red curve is the normal density of the same mean and standard deviation.</p>\n<div class=\"grid "
                 "three\">");
  for (std::string_view a : html::kTableOrder) {
    if (in.compared[angle_index(a)]) fmt::format_to(o, "{}", chart(fmt::format("histogram-{}", a), a));
  }
  fmt::format_to(o, "</div></section>\n");
  return fmt::to_string(out);
}

std::string clocks_section(const nlohmann::json& s, const std::string& dir) {
  fmt::memory_buffer out;
  auto o = std::back_inserter(out);
  fmt::format_to(o,
                 "<section id=\"clocks\"><h2>Logger clock</h2>\n<p>The logger's stamp minus the time in each logged "
                 "<code>$--ZDA</code> and <code>$--RMC</code> (consistent: within 5 s of the stamp). The samples "
                 "take the logger's stamps; these sentences date nothing, and those whose time is not the logger's "
                 "are listed, not trusted.</p>\n<table id=\"clocks-table\" class=\"data\"><thead><tr><th>file</th>"
                 "<th>sentence</th><th class=\"num\">compared</th><th class=\"num\">consistent</th><th class=\"num\">"
                 "median</th><th class=\"num\">min</th><th class=\"num\">max</th></tr></thead><tbody>\n");
  const nlohmann::json& clocks = member(s, "clocks");
  for (std::size_t i = 0; clocks.is_array() && i < clocks.size(); ++i) {
    const nlohmann::json& c = clocks[i];
    const std::string file = member(c, "file").is_string() ? member(c, "file").get<std::string>() : "";
    const nlohmann::json& sentences = member(c, "sentences");
    if (!sentences.is_object() || sentences.empty()) {
      fmt::format_to(o, "<tr><td>{}</td><td>none</td><td class=\"num\">0</td><td class=\"num\">0</td><td></td><td></td>"
                        "<td></td></tr>\n",
                     html::file(file, dir));
    }
    for (const auto& item : sentences.items()) {
      const std::string type = item.key();
      const std::string base = pointer({"clocks", std::to_string(i), "sentences", type});
      fmt::format_to(o, "<tr><td>{}</td><td>{}</td>{}{}{}{}{}</tr>\n", html::file(file, dir), escape(type),
                     value(s, base + "/compared", Unit::count, "td", "num"),
                     value(s, base + "/consistent", Unit::count, "td", "num"),
                     value(s, base + "/logger_minus_sentence_s/median", Unit::ms, "td", "num"),
                     value(s, base + "/logger_minus_sentence_s/min", Unit::ms, "td", "num"),
                     value(s, base + "/logger_minus_sentence_s/max", Unit::ms, "td", "num"));
    }
  }
  fmt::format_to(o, "</tbody></table>\n");
  for (std::size_t i = 0; clocks.is_array() && i < clocks.size(); ++i) {
    const nlohmann::json& untrusted = member(clocks[i], "untrusted");
    if (!untrusted.is_object() || untrusted.empty()) continue;
    const std::string file = member(clocks[i], "file").is_string() ? member(clocks[i], "file").get<std::string>() : "";
    fmt::format_to(o, "<p class=\"warning\">Not trusted in {}:</p><table class=\"data\"><tbody>\n", html::file(file, dir));
    for (const auto& [reason, r] : untrusted.items()) {
      std::string lines;
      const nlohmann::json& first = member(r, "first");
      for (std::size_t k = 0; first.is_array() && k < first.size(); ++k) lines += (k ? ", " : "") + first[k].dump();
      fmt::format_to(o, "<tr><td>{}</td>{}<td class=\"examples\">lines {}{}</td></tr>\n", escape(reason),
                     value(s, pointer({"clocks", std::to_string(i), "untrusted", reason, "count"}), Unit::count, "td", "num"),
                     lines, member(r, "count").is_number() && member(r, "count").get<double>() > static_cast<double>(first.size())
                                ? ", &hellip;"
                                : "");
    }
    fmt::format_to(o, "</tbody></table>\n");
  }
  fmt::format_to(o, "</section>\n");
  return fmt::to_string(out);
}

void reasons(Out o, const nlohmann::json& s, const std::string& base, std::string_view where) {
  const nlohmann::json& account = s.at(nlohmann::json::json_pointer(base));
  const nlohmann::json& rejected = member(account, "rejected");
  if (!rejected.is_object()) return;
  for (const auto& [reason, count] : rejected.items()) {
    const nlohmann::json& first = member(member(member(account, "rejected_first"), reason), "first");
    std::string examples;
    for (std::size_t i = 0; first.is_array() && i < first.size(); ++i) examples += (i ? ", " : "") + first[i].dump();
    if (first.is_array() && count.is_number() && count.get<double>() > static_cast<double>(first.size())) {
      examples += ", &hellip;";
    }
    fmt::format_to(o, "<tr class=\"reason\"><td>{}</td>{}<td class=\"examples\">{}</td></tr>\n", escape(reason),
                   value(s, base + pointer({"rejected", reason}), Unit::count, "td", "num"),
                   examples.empty() ? std::string() : fmt::format("{} {}", where, examples));
  }
}

std::string accounting_section(const nlohmann::json& s, const std::string& dir) {
  fmt::memory_buffer out;
  auto o = std::back_inserter(out);
  fmt::format_to(o,
                 "<section id=\"accounting\"><h2>Accounting</h2>\n<p>Where every reference sample and every input "
                 "line went: used, or counted under its reason with the first line numbers.</p>\n<div class=\"grid "
                 "two\"><div><h3>Reference samples (the epochs)</h3><table id=\"accounting-epochs\" class=\"data\">"
                 "<tbody>\n<tr><th scope=\"row\">reference samples</th>{}<td></td></tr>\n<tr><th scope=\"row\">"
                 "compared with the sensor</th>{}<td></td></tr>\n<tr class=\"group\"><th scope=\"row\" colspan=\"3\">"
                 "not compared</th></tr>\n",
                 value(s, "/epochs/reference", Unit::count, "td", "num"), value(s, "/epochs/compared", Unit::count, "td", "num"));
  reasons(o, s, "/epochs", "reference lines");
  fmt::format_to(o, "</tbody></table></div>\n<div><h3>Input lines</h3><table id=\"accounting-lines\" class=\"data\">"
                    "<tbody>\n");
  for (const char* role : {"sensor", "reference"}) {
    const std::string base = fmt::format("/{}_lines", role);
    const nlohmann::json& account = member(s, std::string(role) + "_lines");
    const std::string file = member(account, "file").is_string() ? member(account, "file").get<std::string>() : "";
    fmt::format_to(o, "<tr class=\"group\"><th scope=\"row\" colspan=\"3\">{} {}</th></tr>\n", role, html::file(file, dir));
    fmt::format_to(o, "<tr><td>lines read</td>{}<td></td></tr>\n<tr><td>used</td>{}<td></td></tr>\n",
                   value(s, base + "/read", Unit::count, "td", "num"), value(s, base + "/used", Unit::count, "td", "num"));
    reasons(o, s, base, "lines");
    if (member(account, "unchecked").is_number() && member(account, "unchecked").get<double>() > 0) {
      fmt::format_to(o, "<tr><td>without a checksum (accepted)</td>{}<td></td></tr>\n",
                     value(s, base + "/unchecked", Unit::count, "td", "num"));
    }
  }
  fmt::format_to(o, "</tbody></table></div></div></section>\n");
  return fmt::to_string(out);
}

std::string time_span_text(const calibration::Differences& d) {
  if (d.empty()) return "no compared epoch";
  const std::string first = format_iso(d.front().time, 0), last = format_iso(d.back().time, 0);
  return fmt::format("{} {} &ndash; {}{} GPST", first.substr(0, 10), first.substr(11),
                     last.substr(0, 10) == first.substr(0, 10) ? "" : last.substr(0, 10) + " ", last.substr(11));
}

}  // namespace

std::string reference_report_html(const ReferenceHtmlInput& in, const ReportAssets& assets) {
  if (!in.survey.sensor || !in.survey.reference) {
    throw std::invalid_argument("reference_report_html: the survey needs [sensor] and [reference]");
  }
  fmt::memory_buffer out;
  auto o = std::back_inserter(out);
  const std::string survey_name = escape(std::filesystem::path(in.survey.path).filename().string());
  fmt::format_to(o,
                 "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<meta name=\"viewport\" "
                 "content=\"width=device-width, initial-scale=1\">\n<meta name=\"generator\" content=\"{}\">\n"
                 "<link rel=\"icon\" href=\"data:,\">\n"
                 "<title>attcal comparison with a reference &mdash; {}</title>\n<style>\n{}\n</style>\n<style>\n{}\n"
                 "</style>\n</head>\n<body>\n<header class=\"masthead\"><div class=\"inner\"><div class=\"brand\">"
                 "attcal comparison with a reference</div><h1>Attitude sensor against another attitude source</h1>"
                 "<p class=\"meta\"><code>{}</code> &middot; {} &middot; {} against {}</p></div></header>\n",
                 escape(version_line()), survey_name, assets.chart_style, assets.page_style, escape(in.survey.path),
                 time_span_text(in.differences),
                 escape(std::filesystem::path(in.survey.sensor->file).filename().string()),
                 escape(std::filesystem::path(in.survey.reference->source.file).filename().string()));
  fmt::format_to(o,
                 "<nav class=\"toc\"><div class=\"inner\"><a href=\"#verdict\">Verdict</a><a href=\"#correction\">"
                 "Correction</a><a href=\"#trial\">Comparison</a><a href=\"#tables\">Table</a><a href=\"#attitude\">"
                 "Attitude</a><a href=\"#differences\">Differences</a><a href=\"#histograms\">Histograms</a><a "
                 "href=\"#latency\">Latency</a><a href=\"#misalignment\">Misalignment</a><a href=\"#uncertainty\">"
                 "Uncertainty</a><a href=\"#clocks\">Clocks</a><a href=\"#accounting\">Accounting</a></div></nav>\n"
                 "<main class=\"inner\">\n<noscript><p class=\"warning\">The figures need JavaScript; the tables are "
                 "complete without it.</p></noscript>\n");
  fmt::format_to(o, "{}{}{}{}", verdict_section(in), comparison_section(in), table_section(in), figure_sections(in));
  fmt::format_to(o, "{}{}{}{}{}", html::latency_section(in.summary), html::misalignment_section(in.summary),
                 html::uncertainty_section(in.summary), clocks_section(in.summary, in.survey.dir),
                 accounting_section(in.summary, in.survey.dir));
  fmt::format_to(o,
                 "</main>\n<footer><div class=\"inner\">Written by {} with uPlot (MIT licence) embedded; the "
                 "numbers of every table are those of summary.json. Times GPST.</div></footer>\n"
                 "<script type=\"application/json\" id=\"attcal-data\">{}</script>\n<!-- uPlot, embedded under its "
                 "licence:\n{}-->\n<script>\n{}\n</script>\n<script>\n{}\n</script>\n</body>\n</html>\n",
                 escape(version_line()), html::embeddable(page_data(in)), assets.chart_licence, assets.chart_script,
                 assets.page_script);
  return fmt::to_string(out);
}

}  // namespace attcal::report
