// SPDX-License-Identifier: MIT
// attcal demo: the whole chain on the shipped demo trial (data/demo).

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "attcal/io/survey.hpp"
#include "attcal/report/report_assets.hpp"
#include "attcal/trial/outputs.hpp"
#include "attcal/trial/trial_run.hpp"
#include "attcal/trial/trial_stream.hpp"
#include "command.hpp"
#include "data_dir.hpp"
#include "progress.hpp"

namespace attcal::cli {

Runner add_demo_command(CLI::App& app) {
  struct Options {
    std::string data = (data_dir() / "demo").lexically_normal().string();
    std::string out = "attcal-demo-out";
  };
  auto o = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("demo", "Run the whole chain on the shipped demo trial and print the result.");
  sub->add_option("--data", o->data, "Folder with the demo's survey.toml")->capture_default_str();
  sub->add_option("--out", o->out, "Output folder")->capture_default_str();
  return [o]() {
    const io::Survey survey = io::read_survey((std::filesystem::path(o->data) / "survey.toml").string());
    const report::ReportAssets assets = report::read_report_assets((data_dir() / "report").lexically_normal().string());
    auto progress = std::make_unique<Progress>(false);
    const trial::TrialRun run = trial::stream_trial_into(survey, o->out, progress->stream_options());
    progress->stage("writing the outputs");
    trial::write_trial_outputs(run, survey, o->out, assets);
    progress.reset();
    std::printf("%s", trial::trial_report_markdown(run, survey).c_str());
    std::printf("Wrote %s/{attitude.csv,comparison.csv,summary.json,report.md,report.html}\n", o->out.c_str());
    return kExitOk;
  };
}

}  // namespace attcal::cli
