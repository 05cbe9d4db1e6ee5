// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Writing a run's files into its output folder (created when missing).

#include <functional>
#include <string>

#include "attcal/report/report_assets.hpp"
#include "attcal/report/text_sink.hpp"
#include "attcal/trial/attitude_run.hpp"
#include "attcal/trial/trial_run.hpp"

namespace attcal::trial {

/// Writes `text` to dir/name; throws InputError naming the path when it cannot.
void write_output_file(const std::string& dir, const std::string& name, const std::string& text);

/// Writes to dir/name the text `produce` hands to the sink it is given, piece by piece as it
/// comes (report/text_sink.hpp); throws InputError naming the path when it cannot.
void write_output_file(const std::string& dir, const std::string& name,
                       const std::function<void(const report::TextSink&)>& produce);

/// attitude.csv and summary.json (epoch and position-line accounting) of an attitude run of
/// `survey`; from raw GNSS also the baselines' files and summary (baseline_outputs.hpp).
void write_attitude_outputs(const AttitudeRun& run, const io::Survey& survey, const std::string& dir);

/// summary.json of a field check, as design.md specifies it.
nlohmann::json trial_summary(const TrialRun& run);
/// The same with what only the survey can say: from raw GNSS, "gnss_baselines".
nlohmann::json trial_summary(const TrialRun& run, const io::Survey& survey);

/// report.md: Tables 2 and 3, the verdict, the accounting.
std::string trial_report_markdown(const TrialRun& run, const io::Survey& survey);

/// report.html (report/html_report.hpp): the same numbers as summary.json, with the figures;
/// `assets` from report::read_report_assets.
std::string trial_report_html(const TrialRun& run, const io::Survey& survey, const report::ReportAssets& assets);

/// attitude.csv, comparison.csv, summary.json, report.md with its figures (figures/*.svg,
/// report/trial_figures.hpp) and report.html of a field check; from
/// raw GNSS also the baselines' files (baseline_outputs.hpp).
void write_trial_outputs(const TrialRun& run, const io::Survey& survey, const std::string& dir,
                         const report::ReportAssets& assets);

}  // namespace attcal::trial
