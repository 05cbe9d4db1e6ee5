// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Writing a run's files into its output folder (created when missing).

#include <cstdio>
#include <functional>
#include <memory>
#include <string>

#include "attcal/report/report_assets.hpp"
#include "attcal/report/text_sink.hpp"
#include "attcal/trial/attitude_run.hpp"
#include "attcal/trial/trial_run.hpp"
#include "attcal/trial/trial_stream.hpp"

namespace attcal::trial {

/// An output file written piece by piece (report/text_sink.hpp), the folder created when missing.
/// The text goes to dir/name.part, renamed to dir/name when committed: a file not committed (a
/// run that stopped on an error) is removed, so that no output is left half written and a
/// previous run's file of that name stays as it was. Throws InputError naming the path when it
/// cannot create, write or rename it.
class OutputFile {
 public:
  OutputFile(const std::string& dir, const std::string& name);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  /// Writes the pieces handed to it; valid while the file is open.
  const report::TextSink& sink() const { return sink_; }
  /// Flushes and closes the file and gives it its name.
  void commit();

 private:
  std::string path_, part_path_;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file_;
  report::TextSink sink_;
};

/// Writes `text` to dir/name; throws InputError naming the path when it cannot.
void write_output_file(const std::string& dir, const std::string& name, const std::string& text);

/// Writes to dir/name the text `produce` hands to the sink it is given, piece by piece as it
/// comes (report/text_sink.hpp); throws InputError naming the path when it cannot.
void write_output_file(const std::string& dir, const std::string& name,
                       const std::function<void(const report::TextSink&)>& produce);

/// attitude.csv (unless the run handed its epochs on: AttitudeRun::epochs_handed_on) and
/// summary.json (epoch and position-line accounting) of an attitude run of `survey`; from raw GNSS also the baselines' files and summary (baseline_outputs.hpp).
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

/// stream_trial (trial_stream.hpp) writing dir/attitude.csv as the epochs are solved
/// (StreamOptions::epochs, `options`' own replaced), so that the run keeps only a compact record
/// of them, and dir/comparison.csv on a thread of its own while the diagnostics run
/// (StreamOptions::compared; TrialRun::comparison_csv_written); write_trial_outputs then writes
/// the other files. Where the run was handed on to the whole-file reading it kept its epochs and
/// wrote neither, and write_trial_outputs writes both. Throws what stream_trial throws, and
/// InputError when a file cannot be written; neither file is left then.
TrialRun stream_trial_into(const io::Survey& survey, const std::string& dir, StreamOptions options = {});

/// attitude.csv (unless the run handed its epochs on: AttitudeRun::epochs_handed_on),
/// comparison.csv (unless TrialRun::comparison_csv_written), summary.json, report.md with its figures (figures/*.svg,
/// report/trial_figures.hpp) and report.html of a field check; from raw GNSS also the baselines'
/// files (baseline_outputs.hpp).
void write_trial_outputs(const TrialRun& run, const io::Survey& survey, const std::string& dir,
                         const report::ReportAssets& assets);

}  // namespace attcal::trial
