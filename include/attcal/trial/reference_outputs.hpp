// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// The output files of a comparison with another attitude source (reference_run.hpp).

#include <nlohmann/json.hpp>
#include <string>

#include "attcal/io/survey.hpp"
#include "attcal/report/report_assets.hpp"
#include "attcal/trial/reference_run.hpp"

namespace attcal::trial {

/// summary.json: "compared_with": "reference", the accounting ("epochs": {"reference",
/// "compared", "rejected", "rejected_first"}, "sensor_lines", "reference_lines"), "angles"
/// ({"compared": [...], "not_compared": {"pitch": "the reference has no pitch", ...}}), the
/// sections of report/reference_report.hpp and those of report/diagnostics_report.hpp.
nlohmann::json reference_summary(const ReferenceRun& run);

/// report.md: the files, the angles compared, sensor - reference, latency, misalignment,
/// correction uncertainty, the logger clock, the accounting.
std::string reference_report_markdown(const ReferenceRun& run, const io::Survey& survey);

/// report.html (report/reference_html.hpp); `assets` from report::read_report_assets.
std::string reference_report_html(const ReferenceRun& run, const io::Survey& survey, const report::ReportAssets& assets);

/// comparison.csv (reference_* columns), summary.json, report.md and report.html into `dir`.
void write_reference_outputs(const ReferenceRun& run, const io::Survey& survey, const std::string& dir,
                             const report::ReportAssets& assets);

}  // namespace attcal::trial
