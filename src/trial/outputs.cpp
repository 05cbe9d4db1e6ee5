// SPDX-License-Identifier: MIT
#include "attcal/trial/outputs.hpp"

#include "attcal/trial/baseline_outputs.hpp"

#include <cstdio>
#include <filesystem>
#include <future>
#include <memory>
#include <optional>
#include <unordered_map>
#include <utility>

#include "attcal/core/angle.hpp"
#include "attcal/core/error.hpp"
#include "attcal/geodesy/geodetic.hpp"
#include "attcal/report/attitude_csv.hpp"
#include "attcal/report/comparison_report.hpp"
#include "attcal/report/diagnostics_report.hpp"
#include "attcal/report/html_report.hpp"
#include "attcal/report/trial_figures.hpp"
#include "attcal/report/motion_report.hpp"
#include "attcal/trial/accounting.hpp"
#include "trial_steps.hpp"

namespace attcal::trial {

void write_output_file(const std::string& dir, const std::string& name, const std::string& text) {
  write_output_file(dir, name, [&text](const report::TextSink& write) { write(text); });
}

OutputFile::OutputFile(const std::string& dir, const std::string& name) : file_(nullptr, &std::fclose) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir, 0, "cannot create output folder: " + ec.message());
  path_ = (std::filesystem::path(dir) / name).string();
  part_path_ = path_ + ".part";
  file_.reset(std::fopen(part_path_.c_str(), "wb"));
  if (!file_) throw InputError(path_, 0, "cannot write");
  sink_ = [this](std::string_view piece) {
    if (!file_ || std::fwrite(piece.data(), 1, piece.size(), file_.get()) != piece.size()) {
      throw InputError(path_, 0, "cannot write");
    }
  };
}

OutputFile::~OutputFile() {
  if (part_path_.empty()) return;  // committed
  file_.reset();
  std::error_code ec;
  std::filesystem::remove(part_path_, ec);
}

void OutputFile::commit() {
  if (part_path_.empty()) return;
  const bool flushed = std::fflush(file_.get()) == 0;
  const bool closed = std::fclose(file_.release()) == 0;
  if (!flushed || !closed) throw InputError(path_, 0, "cannot write");  // the destructor removes the part
  std::error_code ec;
  std::filesystem::rename(part_path_, path_, ec);
  if (ec) throw InputError(path_, 0, "cannot write: " + ec.message());
  part_path_.clear();
}

void write_output_file(const std::string& dir, const std::string& name,
                       const std::function<void(const report::TextSink&)>& produce) {
  OutputFile file(dir, name);
  produce(file.sink());
  file.commit();
}

namespace {

nlohmann::json position_lines_json(const AttitudeRun& run) {
  nlohmann::json j = nlohmann::json::array();
  for (const report::InputAccount& a : position_accounts(run)) j.push_back(report::input_json(a));
  return j;
}

}  // namespace

void write_attitude_outputs(const AttitudeRun& run, const io::Survey& survey, const std::string& dir) {
  if (!run.epochs_handed_on) {
    write_output_file(dir, "attitude.csv",
                      [&](const report::TextSink& write) { report::write_attitude_csv(run.epochs, write); });
  }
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
  md += report::figures_markdown(run.differences(), kFiguresDir);
  if (run.attitude.baselines) md += baselines_markdown(*run.attitude.baselines, baseline_output_info(survey));
  std::vector<report::InputAccount> inputs = position_accounts(run.attitude);
  inputs.push_back(run.sensor_lines);
  md += report::accounting_markdown(run.epochs, inputs);
  return md;
}

namespace {

// Antenna 1's geodetic position at each compared epoch: its record of the epoch's time (an
// epoch takes antenna 1's record time, epoch_assembly.hpp), from the records, or in a streamed
// run (trial_stream.hpp), whose logs keep no records, from what it kept of them.
std::vector<report::TrackPoint> antenna1_track(const TrialRun& run) {
  std::vector<report::TrackPoint> points(run.compared.size());
  if (const std::optional<StreamedPositions>& kept = run.attitude.streamed) {
    // Kept per solved epoch, which the compared epochs index.
    for (std::size_t i = 0; i < run.compared.size(); ++i) {
      const auto& p = kept->antenna1_lat_lon_deg[run.compared[i].epoch];
      points[i] = {p[0], p[1]};
    }
    return points;
  }
  if (run.attitude.positions.empty()) return points;
  const calibration::Differences differences = run.differences();
  std::unordered_map<std::int64_t, std::size_t> compared;
  for (std::size_t i = 0; i < differences.size(); ++i) compared.emplace(differences.time(i).ns(), i);
  std::vector<bool> found(points.size(), false);
  for (const io::PositionRecord& r : run.attitude.positions.front().records) {
    const auto it = compared.find(r.time.ns());
    if (it == compared.end() || found[it->second]) continue;  // a duplicate in an epoch is not its record
    found[it->second] = true;
    const Eigen::Vector2d p = detail::track_point(io::geodetic_of(r));
    points[it->second] = {p[0], p[1]};
  }
  return points;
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

namespace detail {

Eigen::Vector2d track_point(const geodesy::Geodetic& g) { return {rad_to_deg(g.lat_rad), rad_to_deg(g.lon_rad)}; }

}  // namespace detail

std::string trial_report_html(const TrialRun& run, const io::Survey& survey, const report::ReportAssets& assets) {
  const nlohmann::json summary = trial_summary(run, survey);
  const std::vector<report::TrackPoint> track = antenna1_track(run);
  std::vector<report::DataSpan> spans;
  // A streamed run keeps each log's span without its records (trial_stream.hpp).
  const auto kept_span = [](std::string what, std::string file, const RecordSpan& kept) {
    return report::DataSpan{std::move(what), std::move(file), kept.records, kept.first, kept.last};
  };
  spans.push_back(run.attitude.streamed
                      ? kept_span("GNSS epochs", "", run.attitude.streamed->epochs)
                      : data_span("GNSS epochs", "", run.attitude.epochs, [](const auto& e) { return e.time; }));
  for (std::size_t i = 0; i < run.attitude.positions.size(); ++i) {
    const io::PositionLog& log = run.attitude.positions[i];
    std::string what = "positions " + (i < survey.antennas.size() ? survey.antennas[i].name : std::to_string(i + 1));
    spans.push_back(run.attitude.streamed ? kept_span(std::move(what), log.source, run.attitude.streamed->spans[i])
                                          : data_span(std::move(what), log.source, log.records,
                                                      [](const auto& r) { return r.time; }));
  }
  spans.push_back(run.sensor_samples ? kept_span("sensor samples", run.sensor.source, *run.sensor_samples)
                                     : data_span("sensor samples", run.sensor.source, run.sensor.samples,
                                                 [](const auto& a) { return a.time; }));
  spans.push_back(data_span("compared epochs", "", run.differences(), [](const auto& d) { return d.time; }));
  return report::report_html({.survey = survey,
                              .summary = summary,
                              .comparison = run.comparison,
                              .epochs = spans.front(),
                              .solved = run.solved.series,
                              .solved_sd_rad = run.solved.sd_rad,
                              .differences = run.differences(),
                              .track = track,
                              .spans = spans},
                             assets);
}

TrialRun stream_trial_into(const io::Survey& survey, const std::string& dir, StreamOptions options) {
  OutputFile file(dir, "attitude.csv");
  report::AttitudeCsvWriter csv(file.sink());
  options.epochs = [&csv](const attitude::EpochAttitude& e) { csv.add(e); };
  // comparison.csv on a thread of its own beside the diagnostics; the future is declared after
  // the file, so that on an error it waits for the thread before the file is removed.
  std::optional<OutputFile> comparison;
  std::future<void> comparison_written;
  options.compared = [&](const calibration::Differences& differences) {
    comparison.emplace(dir, "comparison.csv");
    comparison_written = std::async(std::launch::async, [&sink = comparison->sink(), differences] {
      report::write_comparison_csv(differences, sink);
    });
  };
  TrialRun run = stream_trial(survey, options);
  if (comparison_written.valid()) comparison_written.get();  // its error first: then neither file is kept
  if (run.attitude.epochs_handed_on) {
    csv.finish();
    file.commit();
  }
  if (comparison) {
    comparison->commit();
    run.comparison_csv_written = true;
  }
  return run;
}

void write_trial_outputs(const TrialRun& run, const io::Survey& survey, const std::string& dir,
                         const report::ReportAssets& assets) {
  // summary.json first: it makes the folder the two threads then write into.
  write_output_file(dir, "summary.json", trial_summary(run, survey).dump(2) + "\n");
  // Two threads: report.html (the longest to build) on one, the rest on the other.
  std::future<void> second = std::async(std::launch::async, [&] {
    write_output_file(dir, "report.html", trial_report_html(run, survey, assets));
  });
  if (!run.attitude.epochs_handed_on) {
    write_output_file(dir, "attitude.csv",
                      [&](const report::TextSink& write) { report::write_attitude_csv(run.attitude.epochs, write); });
  }
  if (!run.comparison_csv_written) {
    write_output_file(dir, "comparison.csv",
                      [&](const report::TextSink& write) { report::write_comparison_csv(run.differences(), write); });
  }
  write_output_file(dir, "report.md", trial_report_markdown(run, survey));
  const std::string figures = (std::filesystem::path(dir) / kFiguresDir).string();
  for (const report::Figure& f : report::trial_figures(run.differences())) write_output_file(figures, f.file, f.svg);
  if (run.attitude.baselines) write_baseline_files(*run.attitude.baselines, baseline_output_info(survey), dir);
  second.get();
}

}  // namespace attcal::trial
