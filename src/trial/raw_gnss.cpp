// SPDX-License-Identifier: MIT
#include "attcal/trial/raw_gnss.hpp"

#include <cassert>

#include "attcal/core/angle.hpp"
#include "attcal/gnss/system_choice.hpp"

namespace attcal::trial {

gnss::BaselineFilterOptions baseline_options(const io::Survey& survey) {
  const io::GnssSection& g = survey.gnss;
  gnss::BaselineFilterOptions o;
  o.elevation_mask_rad = deg_to_rad(g.elevation_mask_deg);
  o.systems = gnss::parse_system_letters(g.systems).systems;  // checked by the survey reader
  o.signals = g.signals;
  o.kinematic = g.kinematic;
  o.static_start_s = g.static_start_s;
  o.ratio_threshold = g.ratio_threshold;
  o.ambiguity_mode = g.hold_ambiguities ? gnss::AmbiguityMode::fix_and_hold : gnss::AmbiguityMode::continuous;
  if (g.rigid_body) {
    gnss::RigidBody body;
    for (const io::SurveyAntenna& a : survey.antennas) body.bf_m.push_back(a.xyz_m);
    body.sigma_m = survey.sigma_m;
    o.rigid_body = std::move(body);
  }
  return o;
}

gnss::BaselineRun survey_baselines(const io::Survey& survey, const gnss::ObservationProgress& progress) {
  std::vector<std::string> obs;
  for (const io::SurveyAntenna& a : survey.antennas) obs.push_back(a.observations);
  return gnss::process_baselines(obs, survey.gnss.navigation, baseline_options(survey), progress);
}

std::vector<io::PositionLog> baseline_positions(const gnss::BaselineRun& baselines, const io::Survey& survey) {
  const std::size_t n = survey.antennas.size();
  std::vector<io::PositionLog> logs(n);
  for (std::size_t a = 0; a < n; ++a) logs[a].source = survey.antennas[a].observations;
  for (const gnss::BaselineEpoch& e : baselines.epochs) {
    io::PositionRecord& r1 = logs[0].records.emplace_back();
    r1.time = e.time;
    r1.ecef_m = e.antenna1_ecef_m;
    r1.cov_ecef_m2.setZero();
    r1.quality = io::PositionQuality::fixed;
    r1.line = e.lines[0];
    const Eigen::MatrixXd& cov = e.covariance();
    for (std::size_t a = 1; a < n; ++a) {
      if (!e.present[a - 1]) continue;
      io::PositionRecord& r = logs[a].records.emplace_back();
      r.time = e.time;
      r.ecef_m = e.antenna1_ecef_m + e.best(static_cast<int>(a));
      r.cov_ecef_m2 = cov.block<3, 3>(static_cast<Eigen::Index>(3 * (a - 1)), static_cast<Eigen::Index>(3 * (a - 1)));
      r.quality = e.baseline_fixed[a - 1] ? io::PositionQuality::fixed : io::PositionQuality::floating;
      r.line = e.lines[a];
    }
  }
  for (std::size_t a = 0; a < n; ++a) {
    io::PositionLog& log = logs[a];
    log.rejected = baselines.counts.unused[a];
    log.rejected.merge(baselines.counts.reports[a].rejected);
    log.data_lines = log.records.size() + log.rejected.total();
  }
  return logs;
}

void attach_baseline_covariances(AssembledEpochs& epochs, const AttitudeRun& run) {
  if (!run.baselines || run.positions.empty()) return;
  const std::vector<io::PositionRecord>& antenna1 = run.positions.front().records;
  for (GnssEpoch& g : epochs.epochs) {
    if (g.antenna.empty() || g.antenna[0] == nullptr) continue;
    const auto i = static_cast<std::size_t>(g.antenna[0] - antenna1.data());
    assert(i < run.baselines->epochs.size());
    g.baseline_covariance_ecef_m2 = &run.baselines->epochs[i].covariance();
  }
}

AttitudeRun run_raw_attitude(const io::Survey& survey, const gnss::ObservationProgress& progress) {
  auto baselines = std::make_shared<const gnss::BaselineRun>(survey_baselines(survey, progress));
  std::vector<io::PositionLog> positions = baseline_positions(*baselines, survey);
  return solve_attitude(std::move(positions), antenna_geometry(survey), solve_options(survey),
                        survey.gnss.max_time_offset_s, std::move(baselines));
}

}  // namespace attcal::trial
