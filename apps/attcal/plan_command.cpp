// SPDX-License-Identifier: MIT
// attcal plan SURVEY [--heading H --pitch P --roll R] [--json]: the predicted precision of the
// survey's antenna geometry, across headings and attitudes or at one attitude, and the smallest
// sensor bias the trial resolves. Reads the survey file only (no position or sensor files).

#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "attcal/core/angle.hpp"
#include "attcal/core/error.hpp"
#include "attcal/io/survey.hpp"
#include "attcal/plan/plan_rendering.hpp"
#include "attcal/plan/trial_plan.hpp"
#include "command.hpp"

namespace attcal::cli {

Runner add_plan_command(CLI::App& app) {
  struct Options {
    std::string survey;
    std::optional<double> heading_deg, pitch_deg, roll_deg;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("plan",
                                     "Trial planning: predicted precision of heading, pitch and "
                                     "roll for the survey's antennas and its "
                                     "[plan] GNSS sigma, across headings and attitudes, and the "
                                     "smallest sensor bias the trial resolves.");
  sub->add_option("survey", o->survey, "Survey file (TOML) with a [plan] section")->required();
  sub->add_option("--heading", o->heading_deg,
                  "Only this attitude: marine heading, degrees clockwise from north")
      ->check(CLI::Range(-360.0, 360.0));
  sub->add_option("--pitch", o->pitch_deg, "Only this attitude: pitch, degrees, bow up (default 0)")
      ->check(CLI::Range(-89.0, 89.0));
  sub->add_option("--roll", o->roll_deg,
                  "Only this attitude: roll, degrees, starboard down (default 0)")
      ->check(CLI::Range(-180.0, 180.0));
  sub->add_flag("--json", o->json, "Print JSON instead of text");
  return [o]() {
    const io::Survey survey = io::read_survey(o->survey);
    if (o->heading_deg || o->pitch_deg || o->roll_deg) {
      const plan::PlanModel model = plan::plan_model(survey);
      const attitude::MarineAttitude a{wrap_two_pi(deg_to_rad(o->heading_deg.value_or(0.0))),
                                       deg_to_rad(o->pitch_deg.value_or(0.0)),
                                       deg_to_rad(o->roll_deg.value_or(0.0))};
      const plan::PredictedPrecision p = plan::predict_precision(model, a);
      if (!p.ok) {
        throw InputError(model.file, model.antennas_line,
                         "the antennas' geometry gives no attitude: " + p.status);
      }
      std::fputs((o->json ? plan::precision_json(p) : plan::precision_text(model, p)).c_str(),
                 stdout);
    } else {
      const plan::TrialPlan p = plan::plan_trial(survey);
      std::fputs((o->json ? plan::plan_json(p) : plan::plan_text(p)).c_str(), stdout);
    }
    return kExitOk;
  };
}

}  // namespace attcal::cli
