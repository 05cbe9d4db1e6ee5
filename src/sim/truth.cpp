// SPDX-License-Identifier: MIT
#include "attcal/sim/truth.hpp"

namespace attcal::sim {

TruthGenerator::TruthGenerator(const Scenario& scenario)
    : timeline_(scenario), trajectory_(scenario), bf_m_(3, static_cast<Eigen::Index>(scenario.antennas.antennas.size())) {
  for (Eigen::Index i = 0; i < bf_m_.cols(); ++i) bf_m_.col(i) = scenario.antennas.antennas[static_cast<std::size_t>(i)].xyz_m;
}

EpochTruth TruthGenerator::epoch(std::size_t k) {
  EpochTruth e;
  e.time_gpst = timeline_.gnss_time(k);
  e.t_s = timeline_.gnss_offset_s(k);
  e.attitude = trajectory_.attitude(e.t_s);
  e.course_rad = trajectory_.route().course_rad(e.t_s);
  e.speed_mps = trajectory_.route().speed_mps(e.t_s);
  e.antenna1 = trajectory_.advance_to(e.t_s);
  e.antenna_ecef_m = antenna_positions_ecef(geodesy::ecef_from_geodetic(e.antenna1), e.attitude, bf_m_);
  return e;
}

std::vector<EpochTruth> truth_epochs(const Scenario& scenario) {
  TruthGenerator g(scenario);
  std::vector<EpochTruth> out;
  out.reserve(g.timeline().gnss_epoch_count());
  for (std::size_t k = 0; k < g.timeline().gnss_epoch_count(); ++k) out.push_back(g.epoch(k));
  return out;
}

}  // namespace attcal::sim
