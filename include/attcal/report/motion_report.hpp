// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Rendering of the error diagnostics (calibration/error_bins.hpp) and of what the errors mean
/// for soundings (calibration/sounding_uncertainty.hpp): issue 6, items 4 and 5.
///
/// summary.json (angles in arc seconds, metres; null where not estimated):
///   "diagnostics": {"bins": {
///       "speed_source": "...",          (how the speed over ground was obtained; null: none)
///       "unit": {"heading": "deg", "turn_rate": "deg/s", "speed": "kn", "roll": "deg", "pitch": "deg"},
///       "width": {...}, "epochs_without_value": {...},
///       "heading": [{"low", "high", "centre", "epochs", "variable_mean",
///                    "heading": {"n", "mean_arcsec", "std_arcsec", "se_arcsec", "se_white_arcsec", "n_eff"},
///                    "pitch": {...}, "roll": {...}}, ...],
///       "turn_rate": [...], "speed": [...], "roll": [...], "pitch": [...]}}
///   "soundings": {"depth_m", "beam_angle_deg",
///       "sigma_arcsec": {"installed": {"heading", "pitch", "roll"}, "corrected": {...}},
///       "installed": {"depth_m", "across_m", "along_m", "tvu95_m", "thu95_m"}, "corrected": {...},
///       "s44": [{"order", "tvu_limit_m", "thu_limit_m",
///                "installed": {"tvu_share", "thu_share"}, "corrected": {...}}, ...],
///       "standard": "IHO S-44 Edition 6.0.0 (2020), Table 1"}
/// A share is the sensor's 95 % value over the order's limit: the sensor's part of the budget.

#include <nlohmann/json.hpp>
#include <string>

#include "attcal/calibration/error_bins.hpp"
#include "attcal/calibration/sounding_uncertainty.hpp"

namespace attcal::report {

/// Adds "diagnostics"."bins" (after add_diagnostics_json, which creates "diagnostics").
void add_error_bins_json(const calibration::ErrorBins& bins, nlohmann::json& summary);
/// Adds "soundings".
void add_soundings_json(const calibration::SoundingAssessment& s, nlohmann::json& summary);

/// Section "Error diagnostics" for report.md: a table per variable.
std::string error_bins_markdown(const calibration::ErrorBins& bins);
/// Section "What it means for soundings" for report.md.
std::string soundings_markdown(const calibration::SoundingAssessment& s);

}  // namespace attcal::report
