// SPDX-License-Identifier: MIT
#include "attcal/report/comparison_report.hpp"

#include <fmt/compile.h>
#include <fmt/format.h>

#include <cmath>
#include <iterator>

#include "attcal/calibration/dms.hpp"
#include "attcal/core/angle.hpp"
#include "text_pieces.hpp"

namespace attcal::report {
namespace {

nlohmann::json arcsec(double rad) {
  return std::isfinite(rad) ? nlohmann::json(rad_to_arcsec(rad)) : nlohmann::json(nullptr);
}

nlohmann::json precision_json(const calibration::AngleStatistics& s) {
  return {{"mean", arcsec(s.mean)}, {"std", arcsec(s.std)}, {"min", arcsec(s.min)}, {"max", arcsec(s.max)}};
}

// A comma and v with `decimals` decimals (nothing after the comma where v is not finite).
template <int Decimals>
void put_cell(fmt::memory_buffer& out, double v) {
  out.push_back(',');
  if (std::isfinite(v)) detail::append_fixed(out, v, Decimals);
}

std::string dms(double rad) { return std::isfinite(rad) ? calibration::format_dms(rad) : std::string("-"); }

}  // namespace

nlohmann::json difference_json(const calibration::AngleStatistics& s) {
  return {{"n", s.n},          {"mean", arcsec(s.mean)}, {"std", arcsec(s.std)},
          {"min", arcsec(s.min)}, {"max", arcsec(s.max)},   {"rmse", arcsec(s.rmse)}};
}

void add_comparison_json(const calibration::Comparison& c, nlohmann::json& summary) {
  summary["gnss_precision_arcsec"] = {{"heading", precision_json(c.gnss_sigma_heading)},
                                      {"pitch", precision_json(c.gnss_sigma_pitch)},
                                      {"roll", precision_json(c.gnss_sigma_roll)}};
  summary["sensor_minus_gnss_arcsec"] = {{"heading", difference_json(c.heading.difference)},
                                         {"pitch", difference_json(c.pitch.difference)},
                                         {"roll", difference_json(c.roll.difference)}};
  summary["correction_arcsec"] = {{"heading", arcsec(c.heading.correction_rad)},
                                  {"pitch", arcsec(c.pitch.correction_rad)},
                                  {"roll", arcsec(c.roll.correction_rad)}};
  summary["nominal_pass"] = {{"heading", c.heading.pass}, {"pitch", c.pitch.pass}, {"roll", c.roll.pass}};
}

void write_comparison_csv(const calibration::Differences& differences, const TextSink& write,
                          std::string_view against) {
  fmt::memory_buffer out;
  out.reserve(kTextPieceBytes + 1024);
  fmt::format_to(std::back_inserter(out),
                 "time_gpst,{0}_heading_deg,{0}_pitch_deg,{0}_roll_deg,sensor_heading_deg,sensor_pitch_deg,"
                 "sensor_roll_deg,diff_heading_arcsec,diff_pitch_arcsec,diff_roll_arcsec\n",
                 against);
  auto heading_deg = [](double rad) { return std::isfinite(rad) ? wrap_360_deg(rad_to_deg(rad)) : rad; };
  IsoTimeFormatter iso(3);
  for (const calibration::EpochDifference& d : differences) {
    const std::string_view t = iso(d.time);
    out.append(t.data(), t.data() + t.size());
    put_cell<7>(out, heading_deg(d.gnss.heading_rad));
    put_cell<7>(out, rad_to_deg(d.gnss.pitch_rad));
    put_cell<7>(out, rad_to_deg(d.gnss.roll_rad));
    put_cell<7>(out, heading_deg(d.sensor.heading_rad));
    put_cell<7>(out, rad_to_deg(d.sensor.pitch_rad));
    put_cell<7>(out, rad_to_deg(d.sensor.roll_rad));
    put_cell<2>(out, rad_to_arcsec(d.heading_rad));
    put_cell<2>(out, rad_to_arcsec(d.pitch_rad));
    put_cell<2>(out, rad_to_arcsec(d.roll_rad));
    out.push_back('\n');
    detail::hand_on(out, write);
  }
  detail::hand_on(out, write, true);
}

std::string comparison_csv(const calibration::Differences& differences, std::string_view against) {
  return detail::collect([&](const TextSink& write) { write_comparison_csv(differences, write, against); });
}

std::string comparison_markdown(const calibration::Comparison& c) {
  fmt::memory_buffer out;
  auto o = std::back_inserter(out);
  fmt::format_to(o, "## Table 2 — precision of the GNSS attitude (per-epoch standard deviation)\n\n");
  fmt::format_to(o, "| | pitch | roll | heading |\n|---|---|---|---|\n");
  const calibration::AngleStatistics* t2[3] = {&c.gnss_sigma_pitch, &c.gnss_sigma_roll, &c.gnss_sigma_heading};
  fmt::format_to(o, "| mean | {} | {} | {} |\n", dms(t2[0]->mean), dms(t2[1]->mean), dms(t2[2]->mean));
  fmt::format_to(o, "| std | {} | {} | {} |\n", dms(t2[0]->std), dms(t2[1]->std), dms(t2[2]->std));
  fmt::format_to(o, "| min | {} | {} | {} |\n", dms(t2[0]->min), dms(t2[1]->min), dms(t2[2]->min));
  fmt::format_to(o, "| max | {} | {} | {} |\n\n", dms(t2[0]->max), dms(t2[1]->max), dms(t2[2]->max));

  fmt::format_to(o, "## Table 3 — attitude sensor minus GNSS\n\n");
  fmt::format_to(o, "| | pitch | roll | heading |\n|---|---|---|---|\n");
  const calibration::AngleComparison* t3[3] = {&c.pitch, &c.roll, &c.heading};
  fmt::format_to(o, "| epochs | {} | {} | {} |\n", t3[0]->difference.n, t3[1]->difference.n, t3[2]->difference.n);
  fmt::format_to(o, "| mean | {} | {} | {} |\n", dms(t3[0]->difference.mean), dms(t3[1]->difference.mean),
                 dms(t3[2]->difference.mean));
  fmt::format_to(o, "| std | {} | {} | {} |\n", dms(t3[0]->difference.std), dms(t3[1]->difference.std),
                 dms(t3[2]->difference.std));
  fmt::format_to(o, "| min | {} | {} | {} |\n", dms(t3[0]->difference.min), dms(t3[1]->difference.min),
                 dms(t3[2]->difference.min));
  fmt::format_to(o, "| max | {} | {} | {} |\n", dms(t3[0]->difference.max), dms(t3[1]->difference.max),
                 dms(t3[2]->difference.max));
  fmt::format_to(o, "| RMSE (accuracy) | {} | {} | {} |\n", dms(t3[0]->difference.rmse), dms(t3[1]->difference.rmse),
                 dms(t3[2]->difference.rmse));
  fmt::format_to(o, "| correction (add to the sensor) | {} | {} | {} |\n", dms(t3[0]->correction_rad),
                 dms(t3[1]->correction_rad), dms(t3[2]->correction_rad));
  fmt::format_to(o, "| nominal accuracy | {} | {} | {} |\n", dms(t3[0]->nominal_rad), dms(t3[1]->nominal_rad),
                 dms(t3[2]->nominal_rad));
  auto verdict = [](const calibration::AngleComparison& a) {
    return a.difference.n == 0 ? "not compared" : a.pass ? "**pass**" : "**FAIL**";
  };
  fmt::format_to(o, "| verdict (RMSE <= nominal) | {} | {} | {} |\n\n", verdict(*t3[0]), verdict(*t3[1]),
                 verdict(*t3[2]));
  fmt::format_to(o,
                 "The RMSE is the sensor's accuracy as installed; the standard deviation is what remains "
                 "once the correction is applied. Standard deviations are population values (RMSE² = "
                 "mean² + std²).\n\n");
  return fmt::to_string(out);
}

}  // namespace attcal::report
