// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Rendering of a sensor comparison: the summary.json sections of design.md (arc seconds),
/// comparison.csv, and the paper's Tables 2 and 3 for report.md (degrees, minutes, seconds).

#include <nlohmann/json.hpp>
#include <span>
#include <string>

#include "attcal/calibration/comparison.hpp"
#include "attcal/report/text_sink.hpp"

namespace attcal::report {

/// "gnss_precision_arcsec", "sensor_minus_gnss_arcsec", "correction_arcsec", "nominal_pass",
/// added to `summary` with exactly design.md's keys. Statistics of no sample are null.
void add_comparison_json(const calibration::Comparison& c, nlohmann::json& summary);

/// {"n", "mean", "std", "min", "max", "rmse"} of one angle's differences, arc seconds (null
/// where there are none): an angle's entry of "sensor_minus_gnss_arcsec".
nlohmann::json difference_json(const calibration::AngleStatistics& s);

/// comparison.csv: one row per compared epoch,
///   time_gpst,gnss_heading_deg,gnss_pitch_deg,gnss_roll_deg,sensor_heading_deg,sensor_pitch_deg,
///   sensor_roll_deg,diff_heading_arcsec,diff_pitch_arcsec,diff_roll_arcsec
/// (differences sensor - GNSS, heading wrapped to (-180, 180] deg; empty where an angle is
/// missing). `against` names the columns of what the sensor is compared with ("gnss",
/// "reference": reference_heading_deg, ...).
std::string comparison_csv(const calibration::Differences& differences, std::string_view against = "gnss");

/// comparison_csv, handed to `write` in pieces of about kTextPieceBytes as it is formatted.
void write_comparison_csv(const calibration::Differences& differences, const TextSink& write,
                          std::string_view against = "gnss");

/// Table 2 (GNSS precision) and Table 3 (sensor - GNSS) as Markdown tables in the paper's
/// order (pitch, roll, heading) and DMS form, followed by the correction and the verdict.
std::string comparison_markdown(const calibration::Comparison& c);

}  // namespace attcal::report
