// SPDX-License-Identifier: MIT
// attcal simulate SCENARIO --out DIR: a deterministic sea trial with its truth (docs/scenario.md).

#include <cstdio>
#include <memory>
#include <string>

#include "attcal/sim/scenario.hpp"
#include "attcal/sim/simulate.hpp"
#include "command.hpp"

namespace attcal::cli {

Runner add_simulate_command(CLI::App& app) {
  struct Options {
    std::string scenario;
    std::string out;
    bool quiet = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "simulate", "Simulate a sea trial: antenna .pos files (or RINEX observations), an attitude sensor log, survey.toml and the truth.");
  sub->add_option("scenario", o->scenario, "Scenario file (TOML, docs/scenario.md)")->required();
  sub->add_option("--out", o->out, "Output folder")->required();
  sub->add_flag("--quiet,-q", o->quiet, "Print nothing on success");
  return [o]() {
    const sim::Scenario scenario = sim::read_scenario(o->scenario);
    const sim::SimulationSummary s = sim::simulate(scenario, o->out);
    if (!o->quiet) {
      std::printf("Simulated %zu GNSS epochs from %s to %s GPST, %zu antennas, %zu sensor lines (%zu corrupted); "
                  "wrote %s/survey.toml\n",
                  s.gnss_epochs, format_iso(s.first_epoch_gpst).c_str(), format_iso(s.last_epoch_gpst).c_str(),
                  s.antennas.size(), s.sensor.written, s.sensor.corrupted(), o->out.c_str());
      if (s.rinex.written) {
        std::printf("RINEX observations in %s/rinex/ from %s, %zu cycle slips injected\n", o->out.c_str(),
                    s.rinex.navigation.c_str(), s.rinex.slips.size());
      }
    }
    return kExitOk;
  };
}

}  // namespace attcal::cli
