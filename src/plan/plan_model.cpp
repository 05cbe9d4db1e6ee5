// SPDX-License-Identifier: MIT
#include "attcal/plan/plan_model.hpp"

#include "attcal/core/error.hpp"

namespace attcal::plan {

const io::PlanSection& plan_section(const io::Survey& survey) {
  if (!survey.plan) {
    throw InputError(survey.path, survey.last_line,
                     "no [plan] section: attcal plan needs [plan] gnss_sigma_enu_m = [e, n, u] "
                     "(GNSS sd of each antenna, metres)");
  }
  return *survey.plan;
}

PlanModel plan_model(const io::Survey& survey) {
  const io::PlanSection& section = plan_section(survey);
  PlanModel m;
  for (const io::SurveyAntenna& a : survey.antennas) {
    m.names.push_back(a.name);
    m.bf_m.push_back(a.xyz_m);
  }
  m.survey_sigma_m = survey.sigma_m;
  m.gnss_sigma_enu_m = section.gnss_sigma_enu_m;
  m.covariance = survey.gnss.covariance;
  m.adjustment.max_iterations = survey.adjustment.max_iterations;
  m.file = survey.path;
  m.antennas_line = survey.antennas.empty() ? 0 : survey.antennas.front().line;
  return m;
}

}  // namespace attcal::plan
