// SPDX-License-Identifier: MIT
// attcal attitude SURVEY [--out DIR]: positions -> attitude.csv and the epoch accounting.

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "attcal/core/error.hpp"
#include "attcal/io/survey.hpp"
#include "attcal/trial/attitude_run.hpp"
#include "attcal/trial/outputs.hpp"
#include "attcal/trial/trial_stream.hpp"
#include "command.hpp"
#include "output_dir.hpp"
#include "progress.hpp"

namespace attcal::cli {

Runner add_attitude_command(CLI::App& app) {
  struct Options {
    std::string survey;
    std::string out;
    bool quiet = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("attitude", "Compute heading, pitch and roll with their precision for every GNSS "
                                                 "epoch of a survey; write attitude.csv and summary.json.");
  sub->add_option("survey", o->survey, "Survey file (TOML)")->required();
  sub->add_option("--out", o->out, "Output folder (default: the survey's [output] dir, else out/ beside it)");
  sub->add_flag("--quiet,-q", o->quiet, "Print nothing on success");
  return [o]() {
    const io::Survey survey = io::read_survey(o->survey);
    if (survey.reference) {
      throw InputError(survey.path, 0, "no [antennas]: the survey compares the sensor with its [reference] (attcal run)");
    }
    auto progress = std::make_unique<Progress>(o->quiet);
    const trial::AttitudeRun run = trial::stream_attitude(survey, progress->stream_options());
    const std::string dir = output_dir(survey, o->out);
    progress->stage("writing the outputs");
    trial::write_attitude_outputs(run, survey, dir);
    progress.reset();
    if (!o->quiet) {
      std::printf("%zu GNSS epochs, %zu solved, %zu rejected; wrote %s/attitude.csv and summary.json\n",
                  run.epochs.size(), run.solved, run.rejected_epochs.total(), dir.c_str());
      for (const auto& [reason, r] : run.rejected_epochs.reasons()) std::printf("  rejected: %zu %s\n", r.count, reason.c_str());
    }
    return kExitOk;
  };
}

}  // namespace attcal::cli
