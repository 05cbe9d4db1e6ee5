// SPDX-License-Identifier: MIT
#include "attcal/trial/reference_outputs.hpp"

#include <fmt/format.h>

#include <iterator>

#include "attcal/report/comparison_report.hpp"
#include "attcal/report/diagnostics_report.hpp"
#include "attcal/report/reference_html.hpp"
#include "attcal/report/reference_report.hpp"
#include "attcal/report/summary.hpp"
#include "attcal/trial/outputs.hpp"

namespace attcal::trial {
namespace {

nlohmann::json lines_json(const report::InputAccount& a) {
  const nlohmann::json j = report::input_json(a);
  return {{"read", j["read"]},     {"used", j["used"]}, {"rejected", j["rejected"]}, {"rejected_first", j["rejected_first"]},
          {"file", a.file},        {"unchecked", a.unchecked}};
}

std::array<bool, 3> compared(const AngleCoverage& c) { return {c.compared(0), c.compared(1), c.compared(2)}; }

}  // namespace

nlohmann::json reference_summary(const ReferenceRun& run) {
  nlohmann::json summary;
  summary["compared_with"] = "reference";
  summary["epochs"] = {{"reference", run.epochs.reference},
                       {"compared", run.epochs.compared},
                       {"rejected", report::counts_json(run.epochs.rejected)},
                       {"rejected_first", report::detail_json(run.epochs.rejected)}};
  summary["sensor_lines"] = lines_json(run.sensor_lines);
  summary["reference_lines"] = lines_json(run.reference_lines);
  nlohmann::json angles = {{"compared", nlohmann::json::array()}, {"not_compared", nlohmann::json::object()}};
  for (int a = 0; a < 3; ++a) {
    const std::string name(AngleCoverage::name(a));
    if (run.angles.compared(a)) {
      angles["compared"].push_back(name);
    } else {
      angles["not_compared"][name] = run.angles.why_not(a);
    }
  }
  summary["angles"] = angles;
  report::add_reference_comparison_json(run.comparison, summary);
  report::add_diagnostics_json(run.diagnostics, summary);
  nlohmann::json clocks = nlohmann::json::array();
  for (const io::LoggerClockCheck& c : run.clocks) clocks.push_back(report::clock_json(c));
  summary["clocks"] = clocks;
  return summary;
}

std::string reference_report_markdown(const ReferenceRun& run, const io::Survey& survey) {
  fmt::memory_buffer out;
  auto o = std::back_inserter(out);
  fmt::format_to(o, "# attcal comparison with a reference\n\n");
  fmt::format_to(o, "Survey `{}`: sensor log `{}` compared with reference log `{}`, at the reference's samples.\n\n",
                 survey.path, run.sensor_lines.file, run.reference_lines.file);
  std::string list;
  for (int a = 0; a < 3; ++a) {
    if (run.angles.compared(a)) list += (list.empty() ? "" : ", ") + std::string(AngleCoverage::name(a));
  }
  fmt::format_to(o, "Angles compared: **{}**.", list);
  for (int a = 0; a < 3; ++a) {
    if (!run.angles.compared(a)) fmt::format_to(o, " Not {}: {}.", AngleCoverage::name(a), run.angles.why_not(a));
  }
  fmt::format_to(o,
                 " The latency below is that of the sensor's stamps beyond the reference's (each source's stamps "
                 "are late by its own output delay; only the difference shows here).\n\n");
  const std::array<std::string, 3> why{run.angles.why_not(0), run.angles.why_not(1), run.angles.why_not(2)};
  std::string md = fmt::to_string(out);
  md += report::reference_comparison_markdown(run.comparison, compared(run.angles), why);
  md += report::diagnostics_markdown(run.diagnostics, report::ComparedWith::reference);
  md += report::clocks_markdown(run.clocks);

  fmt::memory_buffer acc;
  auto a = std::back_inserter(acc);
  fmt::format_to(a, "## Accounting\n\n- reference samples (epochs): {}; compared with the sensor: {}; not compared: {}\n",
                 run.epochs.reference, run.epochs.compared, run.epochs.rejected.total());
  md += fmt::to_string(acc);
  md += report::reasons_markdown(run.epochs.rejected, "reference lines");
  for (const report::InputAccount* in : {&run.sensor_lines, &run.reference_lines}) {
    md += fmt::format("- {} `{}`: {} lines read, {} used, {} rejected\n", in->role, in->file, in->lines, in->used,
                      in->rejected.total());
    md += report::reasons_markdown(in->rejected, "lines");
    if (in->unchecked > 0) md += fmt::format("  - {} sentences without a checksum (accepted)\n", in->unchecked);
  }
  md += "\n";
  return md;
}

namespace {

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

std::string reference_report_html(const ReferenceRun& run, const io::Survey& survey, const report::ReportAssets& assets) {
  const nlohmann::json summary = reference_summary(run);
  auto time = [](const auto& item) { return item.time; };
  const std::vector<report::DataSpan> spans{
      data_span("sensor samples read", run.sensor.source, run.sensor.samples, time),
      data_span("reference samples read", run.reference.source, run.reference.samples, time),
      data_span("compared epochs (GPST)", "", run.differences(), time)};
  return report::reference_report_html({.survey = survey,
                                        .summary = summary,
                                        .comparison = run.comparison,
                                        .differences = run.differences(),
                                        .compared = compared(run.angles),
                                        .spans = spans},
                                       assets);
}

void write_reference_outputs(const ReferenceRun& run, const io::Survey& survey, const std::string& dir,
                             const report::ReportAssets& assets) {
  write_output_file(dir, "comparison.csv", [&](const report::TextSink& write) {
    report::write_comparison_csv(run.differences(), write, "reference");
  });
  write_output_file(dir, "summary.json", reference_summary(run).dump(2) + "\n");
  write_output_file(dir, "report.md", reference_report_markdown(run, survey));
  write_output_file(dir, "report.html", reference_report_html(run, survey, assets));
}

}  // namespace attcal::trial
