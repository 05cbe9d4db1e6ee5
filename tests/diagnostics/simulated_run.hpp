// SPDX-License-Identifier: MIT
#pragma once
// One simulated trial run end to end for the diagnostics tests: the scenario is simulated into a
// temporary folder, its survey.toml read and run (trial::run_trial), the folder removed.

#include <unistd.h>

#include <filesystem>
#include <string>

#include "attcal/io/survey.hpp"
#include "attcal/sim/scenario.hpp"
#include "attcal/sim/simulate.hpp"
#include "attcal/trial/trial_run.hpp"

namespace attcal::diagnostics_testing {

struct SimulatedRun {
  sim::SimulationSummary simulation;
  io::Survey survey;
  trial::TrialRun run;
};

inline SimulatedRun simulate_and_run_all(const sim::Scenario& scenario, const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("attcal-diag-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  SimulatedRun out;
  out.simulation = sim::simulate(scenario, dir.string());
  out.survey = io::read_survey((dir / "survey.toml").string());
  out.run = trial::run_trial(out.survey);
  fs::remove_all(dir);
  return out;
}

inline trial::TrialRun simulate_and_run(const sim::Scenario& scenario, const std::string& name) {
  return simulate_and_run_all(scenario, name).run;
}

}  // namespace attcal::diagnostics_testing
