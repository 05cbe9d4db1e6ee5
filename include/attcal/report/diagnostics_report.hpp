// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Rendering of the diagnostics beyond Table 3 (calibration/sensor_diagnostics.hpp): the
/// summary.json sections of issue 6's contract and a report.md section per diagnostic.
///
/// summary.json (arc seconds, seconds; null where not estimated):
///   "latency_s": {"estimate": tau, "sd": sd}
///   "misalignment_arcsec": {"heading": {"estimate", "sd"}, "pitch": {...}, "roll": {...}}
///   "correction_uncertainty_arcsec": {"heading": {"random", "systematic", "combined",
///                                                 "ci95": [low, high]}, "pitch": {...}, "roll": {...}}
/// and, beside them, "diagnostics": what the numbers came from (epochs, n_eff, truncation and
/// HAC bandwidth, white-noise standard errors, the cross-correlation curve as
/// [{"lag_s", "correlation"}, ...], the std each angle's differences have before and after the
/// mounting rotation).

#include <nlohmann/json.hpp>
#include <string>

#include "attcal/calibration/sensor_diagnostics.hpp"

namespace attcal::report {

/// Adds "latency_s", "misalignment_arcsec", "correction_uncertainty_arcsec" and "diagnostics".
void add_diagnostics_json(const calibration::SensorDiagnostics& d, nlohmann::json& summary);

/// What the sensor was compared with: the GNSS attitude, or another sensor (trial/reference_run.hpp).
enum class ComparedWith { gnss, reference };

/// Sections "Latency", "Mounting misalignment" and "Correction uncertainty" for report.md,
/// worded for what the sensor was compared with.
std::string diagnostics_markdown(const calibration::SensorDiagnostics& d, ComparedWith with = ComparedWith::gnss);

}  // namespace attcal::report
