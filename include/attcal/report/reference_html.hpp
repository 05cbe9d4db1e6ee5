// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// report.html of a comparison with another attitude source (trial/reference_run.hpp): one
/// self-contained page, the graphical twin of its report.md, as html_report.hpp is for a field
/// check. Every table value is rendered from summary.json with its JSON pointer (data-summary)
/// and unit (data-unit); the nominal accuracies, which summary.json does not hold, come from the
/// comparison. Content: the verdict per compared angle and the correction to enter; the two logs,
/// the settings, the angles compared and why the others are not, the data spans; sensor minus
/// reference in DMS; both attitudes and their differences over time and the differences'
/// histograms (compared angles only); latency, misalignment, correction uncertainty; the logger
/// clock checks; the accounting of every reference sample and line. The page script
/// (web/report.js) draws the figures; the embedded series are those of a field check's page with
/// the reference's angles in the gnss_* columns and no GNSS precision, track or bins.
///
/// Times are GPST, drawn as clock time on the GPST calendar.

#include <array>
#include <nlohmann/json.hpp>
#include <span>
#include <string>

#include "attcal/calibration/comparison.hpp"
#include "attcal/io/survey.hpp"
#include "attcal/report/html_report.hpp"
#include "attcal/report/report_assets.hpp"

namespace attcal::report {

struct ReferenceHtmlInput {
  const io::Survey& survey;       ///< with [sensor] and [reference]
  const nlohmann::json& summary;  ///< summary.json of the run, as written
  const calibration::Comparison& comparison;
  calibration::Differences differences;  ///< every compared epoch, time order
  std::array<bool, 3> compared{};  ///< heading, pitch, roll
  std::span<const DataSpan> spans;
};

/// The page. Throws std::invalid_argument when the survey has no [sensor] or no [reference].
std::string reference_report_html(const ReferenceHtmlInput& in, const ReportAssets& assets);

}  // namespace attcal::report
