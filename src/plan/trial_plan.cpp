// SPDX-License-Identifier: MIT
#include "attcal/plan/trial_plan.hpp"

namespace attcal::plan {

TrialPlan plan_trial(const io::Survey& survey) {
  TrialPlan p;
  p.model = plan_model(survey);
  p.section = plan_section(survey);
  p.table = precision_table(p.model, p.section);
  p.bias = resolvable_bias(p.table.level.rms_rad, p.section);
  return p;
}

}  // namespace attcal::plan
