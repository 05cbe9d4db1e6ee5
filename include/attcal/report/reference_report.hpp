// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Rendering of a comparison with another attitude source (trial/reference_run.hpp): its
/// summary.json sections and report.md tables, and the logger clock checks
/// (io/logger_clock.hpp).
///
/// summary.json (arc seconds, seconds; null where there is nothing):
///   "sensor_minus_reference_arcsec": {"heading": {"n", "mean", "std", "min", "max", "rmse"}, "pitch", "roll"}
///   "correction_arcsec", "nominal_pass": as for a GNSS comparison (comparison_report.hpp)
///   "clocks": [{"file", "lines": {"read", "compared", "rejected": {...}},
///               "sentences": {"ZDA": {"compared", "consistent", "logger_minus_sentence_s":
///                                     {"median", "min", "max"}}, "RMC": {...}},
///               "untrusted": {"<what is wrong>": {"count", "first": [line, ...]}}, "trusted": bool}]

#include <array>
#include <nlohmann/json.hpp>
#include <span>
#include <string>

#include "attcal/calibration/comparison.hpp"
#include "attcal/io/logger_clock.hpp"

namespace attcal::report {

/// Adds "sensor_minus_reference_arcsec", "correction_arcsec" and "nominal_pass".
void add_reference_comparison_json(const calibration::Comparison& c, nlohmann::json& summary);

/// Table 3's form for sensor - reference (pitch, roll, heading, DMS) over the compared angles
/// (heading, pitch, roll order in `compared`; an angle not compared shows `why_not`), the
/// correction and the verdict.
std::string reference_comparison_markdown(const calibration::Comparison& c, const std::array<bool, 3>& compared,
                                          const std::array<std::string, 3>& why_not);

/// One clock check as its "clocks" entry.
nlohmann::json clock_json(const io::LoggerClockCheck& check);

/// The section "Logger clock": per file, each sentence type's logger-minus-sentence delay and
/// every sentence whose time is not the logger's.
std::string clocks_markdown(std::span<const io::LoggerClockCheck> checks);

}  // namespace attcal::report
