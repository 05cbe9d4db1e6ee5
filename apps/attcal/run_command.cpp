// SPDX-License-Identifier: MIT
// attcal run SURVEY [--out DIR] [--strict] [--quiet] [--json]: the whole field check.

#include <cstdio>
#include <memory>
#include <string>

#include "attcal/io/survey.hpp"
#include "attcal/report/report_assets.hpp"
#include "attcal/trial/outputs.hpp"
#include "attcal/trial/reference_outputs.hpp"
#include "attcal/trial/reference_run.hpp"
#include "attcal/trial/trial_run.hpp"
#include "attcal/trial/trial_stream.hpp"
#include "command.hpp"
#include "data_dir.hpp"
#include "output_dir.hpp"
#include "progress.hpp"

namespace attcal::cli {

namespace {

// A survey with [reference]: the sensor against another attitude source (trial/reference_run.hpp).
int run_reference_comparison(const io::Survey& survey, const std::string& out, bool strict, bool quiet, bool json) {
  const report::ReportAssets assets = report::read_report_assets((data_dir() / "report").lexically_normal().string());
  const trial::ReferenceRun run = trial::run_reference(survey);
  const std::string dir = output_dir(survey, out);
  trial::write_reference_outputs(run, survey, dir, assets);
  if (json) {
    std::printf("%s\n", trial::reference_summary(run).dump(2).c_str());
  } else if (!quiet) {
    std::printf("%s", trial::reference_report_markdown(run, survey).c_str());
    std::printf("Wrote %s/{comparison.csv,summary.json,report.md,report.html}\n", dir.c_str());
  }
  const calibration::Comparison& c = run.comparison;
  auto failed = [](const calibration::AngleComparison& a) { return a.difference.n > 0 && !a.pass; };
  if (strict && (failed(c.heading) || failed(c.pitch) || failed(c.roll))) return kExitNominalExceeded;
  return kExitOk;
}

}  // namespace

Runner add_run_command(CLI::App& app) {
  struct Options {
    std::string survey;
    std::string out;
    bool strict = false;
    bool quiet = false;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "run", "Field check: GNSS attitude, the sensor aligned and compared; writes attitude.csv, comparison.csv, "
             "summary.json, report.md and report.html.");
  sub->add_option("survey", o->survey,
                  "Survey file (TOML); with [reference] instead of [antennas], the sensor is compared with that "
                  "log (comparison.csv, summary.json, report.md, report.html)")
      ->required();
  sub->add_option("--out", o->out, "Output folder (default: the survey's [output] dir, else out/ beside it)");
  sub->add_flag("--strict", o->strict, "Exit with status 3 when an angle's RMSE exceeds the nominal accuracy");
  sub->add_flag("--quiet,-q", o->quiet, "Print nothing on success");
  sub->add_flag("--json", o->json, "Print summary.json on standard output instead of the report");
  return [o]() {
    const io::Survey survey = io::read_survey(o->survey);
    if (survey.reference) return run_reference_comparison(survey, o->out, o->strict, o->quiet, o->json);
    const report::ReportAssets assets = report::read_report_assets((data_dir() / "report").lexically_normal().string());
    auto progress = std::make_unique<Progress>(o->quiet);
    const std::string dir = output_dir(survey, o->out);
    const trial::TrialRun run = trial::stream_trial_into(survey, dir, progress->stream_options());
    progress->stage("writing the outputs");
    trial::write_trial_outputs(run, survey, dir, assets);
    progress.reset();
    if (o->json) {
      std::printf("%s\n", trial::trial_summary(run, survey).dump(2).c_str());
    } else if (!o->quiet) {
      std::printf("%s", trial::trial_report_markdown(run, survey).c_str());
      std::printf("Wrote %s/{attitude.csv,comparison.csv,summary.json,report.md,figures/*.svg,report.html%s}\n", dir.c_str(),
                  run.attitude.baselines ? ",baselines.csv and a .pos per baseline" : "");
    }
    const calibration::Comparison& c = run.comparison;
    auto failed = [](const calibration::AngleComparison& a) { return a.difference.n > 0 && !a.pass; };
    if (o->strict && (failed(c.heading) || failed(c.pitch) || failed(c.roll))) return kExitNominalExceeded;
    return kExitOk;
  };
}

}  // namespace attcal::cli
