// SPDX-License-Identifier: MIT
// attcal demo: the whole chain on the shipped demo trial (data/demo).

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "attcal/io/survey.hpp"
#include "attcal/trial/attitude_run.hpp"
#include "attcal/trial/outputs.hpp"
#include "command.hpp"

namespace attcal::cli {

Runner add_demo_command(CLI::App& app) {
  struct Options {
    std::string data = ATTCAL_DEMO_DIR;
    std::string out = "attcal-demo-out";
  };
  auto o = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("demo", "Run the whole chain on the shipped demo trial and print the result.");
  sub->add_option("--data", o->data, "Folder with the demo's survey.toml")->capture_default_str();
  sub->add_option("--out", o->out, "Output folder")->capture_default_str();
  return [o]() {
    const io::Survey survey = io::read_survey((std::filesystem::path(o->data) / "survey.toml").string());
    const trial::AttitudeRun run = trial::run_attitude(survey);
    trial::write_attitude_outputs(run, o->out);
    std::printf("attcal demo: %s\n", survey.path.c_str());
    std::printf("  %zu GNSS epochs from %zu antennas, %zu solved\n", run.epochs.size(), survey.antennas.size(),
                run.solved);
    for (const auto& [reason, r] : run.rejected_epochs.reasons()) std::printf("  rejected: %zu %s\n", r.count, reason.c_str());
    std::printf("  wrote %s/attitude.csv and summary.json\n", o->out.c_str());
    return kExitOk;
  };
}

}  // namespace attcal::cli
