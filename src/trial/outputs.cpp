// SPDX-License-Identifier: MIT
#include "attcal/trial/outputs.hpp"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <unordered_map>

#include "attcal/core/angle.hpp"
#include "attcal/core/error.hpp"
#include "attcal/geodesy/geodetic.hpp"
#include "attcal/report/attitude_csv.hpp"
#include "attcal/report/comparison_report.hpp"
#include "attcal/report/diagnostics_report.hpp"
#include "attcal/report/html_report.hpp"
#include "attcal/report/motion_report.hpp"
#include "attcal/trial/accounting.hpp"

namespace attcal::trial {

void write_output_file(const std::string& dir, const std::string& name, const std::string& text) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir, 0, "cannot create output folder: " + ec.message());
  const std::string path = (std::filesystem::path(dir) / name).string();
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "wb"), &std::fclose);
  if (!f || std::fwrite(text.data(), 1, text.size(), f.get()) != text.size()) {
    throw InputError(path, 0, "cannot write");
  }
}

namespace {

nlohmann::json position_lines_json(const AttitudeRun& run) {
  nlohmann::json j = nlohmann::json::array();
  for (const report::InputAccount& a : position_accounts(run)) j.push_back(report::input_json(a));
  return j;
}

}  // namespace

void write_attitude_outputs(const AttitudeRun& run, const std::string& dir) {
  write_output_file(dir, "attitude.csv", report::attitude_csv(run.epochs));
  nlohmann::json summary;
  summary["epochs"] = report::epochs_json(epoch_account(run));
  summary["position_lines"] = position_lines_json(run);
  write_output_file(dir, "summary.json", summary.dump(2) + "\n");
}

nlohmann::json trial_summary(const TrialRun& run) {
  nlohmann::json summary;
  summary["epochs"] = report::epochs_json(run.epochs);
  nlohmann::json sensor = report::input_json(run.sensor_lines);
  summary["sensor_lines"] = {{"read", sensor["read"]}, {"used", sensor["used"]}, {"rejected", sensor["rejected"]},
                             {"rejected_first", sensor["rejected_first"]}, {"file", run.sensor_lines.file},
                             {"unchecked", run.sensor_lines.unchecked}};
  report::add_comparison_json(run.comparison, summary);
  report::add_diagnostics_json(run.diagnostics, summary);
  report::add_error_bins_json(run.bins, summary);
  report::add_soundings_json(run.soundings, summary);
  summary["position_lines"] = position_lines_json(run.attitude);
  return summary;
}

std::string trial_report_markdown(const TrialRun& run, const io::Survey& survey) {
  std::string md = "# attcal field check\n\n";
  md += "Survey `" + survey.path + "`: " + std::to_string(survey.antennas.size()) + " antennas, sensor log `" +
        run.sensor_lines.file + "`.\n\n";
  md += report::comparison_markdown(run.comparison);
  md += report::diagnostics_markdown(run.diagnostics);
  md += report::error_bins_markdown(run.bins);
  md += report::soundings_markdown(run.soundings);
  std::vector<report::InputAccount> inputs = position_accounts(run.attitude);
  inputs.push_back(run.sensor_lines);
  md += report::accounting_markdown(run.epochs, inputs);
  return md;
}

namespace {

// Antenna 1's position at each compared epoch, from its record of that epoch's time.
std::vector<report::TrackPoint> antenna1_track(const TrialRun& run) {
  std::vector<report::TrackPoint> track(run.differences.size());
  if (run.attitude.positions.empty()) return track;
  std::unordered_map<std::int64_t, const io::PositionRecord*> by_time;
  for (const io::PositionRecord& r : run.attitude.positions.front().records) by_time.emplace(r.time.ns(), &r);
  for (std::size_t i = 0; i < track.size(); ++i) {
    const auto it = by_time.find(run.differences[i].time.ns());
    if (it == by_time.end()) continue;
    const geodesy::Geodetic g = geodesy::geodetic_from_ecef(it->second->ecef_m);
    track[i] = {rad_to_deg(g.lat_rad), rad_to_deg(g.lon_rad)};
  }
  return track;
}

template <class Items, class TimeOf>
report::DataSpan data_span(std::string what, std::string file, const Items& items, TimeOf time_of) {
  report::DataSpan s{std::move(what), std::move(file), items.size(), {}, {}};
  if (!items.empty()) {
    s.first = time_of(items.front());
    s.last = time_of(items.back());
  }
  return s;
}

}  // namespace

std::string trial_report_html(const TrialRun& run, const io::Survey& survey, const report::ReportAssets& assets) {
  const nlohmann::json summary = trial_summary(run);
  const std::vector<report::TrackPoint> track = antenna1_track(run);
  std::vector<report::DataSpan> spans;
  spans.push_back(data_span("GNSS epochs", "", run.attitude.epochs, [](const auto& e) { return e.time; }));
  for (std::size_t i = 0; i < run.attitude.positions.size(); ++i) {
    const io::PositionLog& log = run.attitude.positions[i];
    spans.push_back(data_span("positions " + (i < survey.antennas.size() ? survey.antennas[i].name : std::to_string(i + 1)),
                              log.source, log.records, [](const auto& r) { return r.time; }));
  }
  spans.push_back(data_span("sensor samples", run.sensor.source, run.sensor.samples, [](const auto& a) { return a.time; }));
  spans.push_back(data_span("compared epochs", "", run.differences, [](const auto& d) { return d.time; }));
  return report::report_html({.survey = survey,
                              .summary = summary,
                              .comparison = run.comparison,
                              .gnss = run.attitude.epochs,
                              .differences = run.differences,
                              .track = track,
                              .spans = spans},
                             assets);
}

void write_trial_outputs(const TrialRun& run, const io::Survey& survey, const std::string& dir,
                         const report::ReportAssets& assets) {
  write_output_file(dir, "attitude.csv", report::attitude_csv(run.attitude.epochs));
  write_output_file(dir, "comparison.csv", report::comparison_csv(run.differences));
  write_output_file(dir, "summary.json", trial_summary(run).dump(2) + "\n");
  write_output_file(dir, "report.md", trial_report_markdown(run, survey));
  write_output_file(dir, "report.html", trial_report_html(run, survey, assets));
}

}  // namespace attcal::trial
