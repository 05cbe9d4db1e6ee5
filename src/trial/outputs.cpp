// SPDX-License-Identifier: MIT
#include "attcal/trial/outputs.hpp"

#include "attcal/trial/baseline_outputs.hpp"

#include <cstdio>
#include <filesystem>
#include <future>
#include <memory>
#include <tuple>
#include <unordered_map>
#include <utility>

#include "attcal/core/angle.hpp"
#include "attcal/core/error.hpp"
#include "attcal/geodesy/geodetic.hpp"
#include "attcal/io/position_stream.hpp"
#include "attcal/report/attitude_csv.hpp"
#include "attcal/report/comparison_report.hpp"
#include "attcal/report/diagnostics_report.hpp"
#include "attcal/report/html_report.hpp"
#include "attcal/report/trial_figures.hpp"
#include "attcal/report/motion_report.hpp"
#include "attcal/trial/accounting.hpp"

namespace attcal::trial {

void write_output_file(const std::string& dir, const std::string& name, const std::string& text) {
  write_output_file(dir, name, [&text](const report::TextSink& write) { write(text); });
}

void write_output_file(const std::string& dir, const std::string& name,
                       const std::function<void(const report::TextSink&)>& produce) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir, 0, "cannot create output folder: " + ec.message());
  const std::string path = (std::filesystem::path(dir) / name).string();
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "wb"), &std::fclose);
  if (!f) throw InputError(path, 0, "cannot write");
  produce([&](std::string_view piece) {
    if (std::fwrite(piece.data(), 1, piece.size(), f.get()) != piece.size()) throw InputError(path, 0, "cannot write");
  });
  if (std::fflush(f.get()) != 0) throw InputError(path, 0, "cannot write");
}

namespace {

nlohmann::json position_lines_json(const AttitudeRun& run) {
  nlohmann::json j = nlohmann::json::array();
  for (const report::InputAccount& a : position_accounts(run)) j.push_back(report::input_json(a));
  return j;
}

}  // namespace

void write_attitude_outputs(const AttitudeRun& run, const io::Survey& survey, const std::string& dir) {
  write_output_file(dir, "attitude.csv",
                    [&](const report::TextSink& write) { report::write_attitude_csv(run.epochs, write); });
  nlohmann::json summary;
  summary["epochs"] = report::epochs_json(epoch_account(run));
  summary["position_lines"] = position_lines_json(run);
  if (run.baselines) {
    const gnss::BaselineOutputInfo info = baseline_output_info(survey);
    summary["gnss_baselines"] = baselines_json(*run.baselines, info);
    write_baseline_files(*run.baselines, info, dir);
  }
  write_output_file(dir, "summary.json", summary.dump(2) + "\n");
}

namespace {
constexpr const char* kFiguresDir = "figures";  // report.md's SVG figures, beside it
}  // namespace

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

nlohmann::json trial_summary(const TrialRun& run, const io::Survey& survey) {
  nlohmann::json summary = trial_summary(run);
  if (run.attitude.baselines) summary["gnss_baselines"] = baselines_json(*run.attitude.baselines, baseline_output_info(survey));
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
  md += report::figures_markdown(run.differences, kFiguresDir);
  if (run.attitude.baselines) md += baselines_markdown(*run.attitude.baselines, baseline_output_info(survey));
  std::vector<report::InputAccount> inputs = position_accounts(run.attitude);
  inputs.push_back(run.sensor_lines);
  md += report::accounting_markdown(run.epochs, inputs);
  return md;
}

namespace {

// Antenna 1's geodetic position at each compared epoch (its record of the epoch's time: an
// epoch takes antenna 1's record time, epoch_assembly.hpp) and the span of its records. A
// streamed run (trial_stream.hpp) keeps the position logs' accounting without their records:
// antenna 1's file is then streamed once more, keeping only what the report draws.
struct Antenna1Track {
  std::vector<report::TrackPoint> points;  // one per compared epoch
  std::size_t records = 0;
  Time first, last;  // in file order
};

Antenna1Track antenna1_track(const TrialRun& run, const io::Survey& survey) {
  Antenna1Track t;
  t.points.resize(run.differences.size());
  if (run.attitude.positions.empty()) return t;
  std::unordered_map<std::int64_t, std::size_t> compared;
  for (std::size_t i = 0; i < run.differences.size(); ++i) compared.emplace(run.differences[i].time.ns(), i);
  std::vector<bool> found(t.points.size(), false);
  auto take = [&](const io::PositionRecord& r) {
    if (t.records++ == 0) t.first = r.time;
    t.last = r.time;
    const auto it = compared.find(r.time.ns());
    if (it == compared.end() || found[it->second]) return;  // a duplicate in an epoch is not its record
    found[it->second] = true;
    const geodesy::Geodetic g = geodesy::geodetic_from_ecef(r.ecef_m);
    t.points[it->second] = {rad_to_deg(g.lat_rad), rad_to_deg(g.lon_rad)};
  };
  const io::PositionLog& log = run.attitude.positions.front();
  const bool records_dropped = log.records.empty() && log.data_lines > log.rejected.total();
  if (!records_dropped || survey.antennas.empty() || survey.antennas.front().positions.empty()) {
    for (const io::PositionRecord& r : log.records) take(r);
    return t;
  }
  io::PositionStream stream(survey.antennas.front().positions, survey.gnss.format, position_read_options(survey.gnss));
  std::vector<io::PositionRecord> block;
  for (bool more = true; more;) {
    block.clear();
    more = stream.read(block);
    for (const io::PositionRecord& r : block) take(r);
  }
  return t;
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
  const nlohmann::json summary = trial_summary(run, survey);
  const Antenna1Track antenna1 = antenna1_track(run, survey);
  std::vector<report::DataSpan> spans;
  spans.push_back(data_span("GNSS epochs", "", run.attitude.epochs, [](const auto& e) { return e.time; }));
  for (std::size_t i = 0; i < run.attitude.positions.size(); ++i) {
    const io::PositionLog& log = run.attitude.positions[i];
    report::DataSpan span = data_span("positions " + (i < survey.antennas.size() ? survey.antennas[i].name : std::to_string(i + 1)),
                                      log.source, log.records, [](const auto& r) { return r.time; });
    if (log.records.empty()) {  // a streamed run: the records are counted, antenna 1's were read again
      span.count = log.data_lines - log.rejected.total();
      span.timed = i == 0 && antenna1.records == span.count;
      if (span.timed) std::tie(span.first, span.last) = std::pair(antenna1.first, antenna1.last);
    }
    spans.push_back(span);
  }
  if (run.sensor.samples.empty() && run.sensor.lines_used > 0) {
    spans.push_back({"sensor lines used", run.sensor.source, run.sensor.lines_used, {}, {}, false});
  } else {
    spans.push_back(data_span("sensor samples", run.sensor.source, run.sensor.samples, [](const auto& a) { return a.time; }));
  }
  spans.push_back(data_span("compared epochs", "", run.differences, [](const auto& d) { return d.time; }));
  return report::report_html({.survey = survey,
                              .summary = summary,
                              .comparison = run.comparison,
                              .gnss = run.attitude.epochs,
                              .differences = run.differences,
                              .track = antenna1.points,
                              .spans = spans},
                             assets);
}

void write_trial_outputs(const TrialRun& run, const io::Survey& survey, const std::string& dir,
                         const report::ReportAssets& assets) {
  // summary.json first: it makes the folder the two threads then write into.
  write_output_file(dir, "summary.json", trial_summary(run, survey).dump(2) + "\n");
  // Two threads: report.html (the longest to build) on one, the rest on the other.
  std::future<void> second = std::async(std::launch::async, [&] {
    write_output_file(dir, "report.html", trial_report_html(run, survey, assets));
  });
  write_output_file(dir, "attitude.csv",
                    [&](const report::TextSink& write) { report::write_attitude_csv(run.attitude.epochs, write); });
  write_output_file(dir, "comparison.csv",
                    [&](const report::TextSink& write) { report::write_comparison_csv(run.differences, write); });
  write_output_file(dir, "report.md", trial_report_markdown(run, survey));
  const std::string figures = (std::filesystem::path(dir) / kFiguresDir).string();
  for (const report::Figure& f : report::trial_figures(run.differences)) write_output_file(figures, f.file, f.svg);
  if (run.attitude.baselines) write_baseline_files(*run.attitude.baselines, baseline_output_info(survey), dir);
  second.get();
}

}  // namespace attcal::trial
