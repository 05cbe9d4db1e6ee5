// SPDX-License-Identifier: MIT
#include "attcal/report/reference_report.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <iterator>

#include "attcal/calibration/dms.hpp"
#include "attcal/core/angle.hpp"
#include "attcal/report/comparison_report.hpp"
#include "attcal/report/summary.hpp"

namespace attcal::report {
namespace {

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }
nlohmann::json arcsec(double rad) { return number(rad_to_arcsec(rad)); }
std::string dms(double rad) { return std::isfinite(rad) ? calibration::format_dms(rad) : std::string("-"); }
std::string ms(double s) { return std::isfinite(s) ? fmt::format("{:.1f} ms", s * 1e3) : std::string("-"); }

}  // namespace

void add_reference_comparison_json(const calibration::Comparison& c, nlohmann::json& summary) {
  summary["sensor_minus_reference_arcsec"] = {{"heading", difference_json(c.heading.difference)},
                                              {"pitch", difference_json(c.pitch.difference)},
                                              {"roll", difference_json(c.roll.difference)}};
  summary["correction_arcsec"] = {{"heading", arcsec(c.heading.correction_rad)},
                                  {"pitch", arcsec(c.pitch.correction_rad)},
                                  {"roll", arcsec(c.roll.correction_rad)}};
  summary["nominal_pass"] = {{"heading", c.heading.pass}, {"pitch", c.pitch.pass}, {"roll", c.roll.pass}};
}

std::string reference_comparison_markdown(const calibration::Comparison& c, const std::array<bool, 3>& compared,
                                          const std::array<std::string, 3>& why_not) {
  fmt::memory_buffer out;
  auto o = std::back_inserter(out);
  // The paper's column order: pitch, roll, heading.
  const int order[3] = {1, 2, 0};
  const calibration::AngleComparison* row[3] = {&c.heading, &c.pitch, &c.roll};
  auto line = [&](const char* label, auto value) {
    fmt::format_to(o, "| {} |", label);
    for (int a : order) fmt::format_to(o, " {} |", compared[a] ? value(*row[a]) : std::string("-"));
    fmt::format_to(o, "\n");
  };
  fmt::format_to(o, "## Sensor minus reference\n\n| | pitch | roll | heading |\n|---|---|---|---|\n");
  line("epochs", [](const calibration::AngleComparison& a) { return std::to_string(a.difference.n); });
  line("mean", [](const calibration::AngleComparison& a) { return dms(a.difference.mean); });
  line("std", [](const calibration::AngleComparison& a) { return dms(a.difference.std); });
  line("min", [](const calibration::AngleComparison& a) { return dms(a.difference.min); });
  line("max", [](const calibration::AngleComparison& a) { return dms(a.difference.max); });
  line("RMSE", [](const calibration::AngleComparison& a) { return dms(a.difference.rmse); });
  line("correction (add to the sensor)", [](const calibration::AngleComparison& a) { return dms(a.correction_rad); });
  line("sensor's nominal accuracy", [](const calibration::AngleComparison& a) { return dms(a.nominal_rad); });
  line("verdict (RMSE <= nominal)", [](const calibration::AngleComparison& a) {
    return std::string(a.difference.n == 0 ? "no epoch" : a.pass ? "**pass**" : "**FAIL**");
  });
  fmt::format_to(o, "\n");
  for (int a : order) {
    if (!compared[a]) fmt::format_to(o, "Not compared: {} ({}).\n", a == 0 ? "heading" : a == 1 ? "pitch" : "roll", why_not[a]);
  }
  fmt::format_to(o,
                 "\nThe differences hold the reference's errors as well as the sensor's: the RMSE and the verdict "
                 "are those of the pair, an upper bound of the sensor's own error only when the reference is the "
                 "better instrument. Standard deviations are population values (RMSE² = mean² + std²).\n\n");
  return fmt::to_string(out);
}

nlohmann::json clock_json(const io::LoggerClockCheck& check) {
  nlohmann::json sentences = nlohmann::json::object();
  for (const io::ClockSentences& s : check.sentences) {
    sentences[s.type] = {{"compared", s.compared},
                         {"consistent", s.consistent},
                         {"logger_minus_sentence_s", {{"median", number(s.median_s)}, {"min", number(s.min_s)},
                                                      {"max", number(s.max_s)}}}};
  }
  return {{"file", check.source},
          {"lines", {{"read", check.lines_read}, {"compared", check.lines_compared}, {"rejected", counts_json(check.rejected)}}},
          {"sentences", sentences},
          {"untrusted", detail_json(check.untrusted)},
          {"trusted", check.untrusted.total() == 0}};
}

std::string clocks_markdown(std::span<const io::LoggerClockCheck> checks) {
  fmt::memory_buffer out;
  auto o = std::back_inserter(out);
  fmt::format_to(o, "## Logger clock\n\n");
  if (checks.empty()) {
    fmt::format_to(o, "No logger-tagged NMEA file to check.\n\n");
    return fmt::to_string(out);
  }
  fmt::format_to(o,
                 "The logger's stamp minus the time in each logged `$--ZDA` and `$--RMC` (consistent: within {} s). "
                 "Samples take the logger's stamps; these sentences date nothing.\n\n"
                 "| file | sentence | compared | consistent | logger − sentence: median | min | max |\n"
                 "|---|---|---|---|---|---|---|\n",
                 io::kClockTolerance_s);
  for (const io::LoggerClockCheck& c : checks) {
    if (c.sentences.empty()) fmt::format_to(o, "| `{}` | none | 0 | 0 | - | - | - |\n", c.source);
    for (const io::ClockSentences& s : c.sentences) {
      fmt::format_to(o, "| `{}` | {} | {} | {} | {} | {} | {} |\n", c.source, s.type, s.compared, s.consistent,
                     ms(s.median_s), ms(s.min_s), ms(s.max_s));
    }
  }
  fmt::format_to(o, "\n");
  for (const io::LoggerClockCheck& c : checks) {
    if (c.untrusted.total() == 0) continue;
    fmt::format_to(o, "**Not trusted** in `{}`:\n", c.source);
    for (const auto& [reason, r] : c.untrusted.reasons()) {
      fmt::format_to(o, "- {} × {}", r.count, reason);
      if (!r.examples.empty()) {
        fmt::format_to(o, " (lines {}{})", fmt::join(r.examples, ", "), r.count > r.examples.size() ? ", ..." : "");
      }
      fmt::format_to(o, "\n");
    }
    fmt::format_to(o, "\n");
  }
  return fmt::to_string(out);
}

}  // namespace attcal::report
