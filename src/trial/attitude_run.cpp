// SPDX-License-Identifier: MIT
#include "attcal/trial/attitude_run.hpp"

#include "attcal/core/angle.hpp"
#include "attcal/io/nmea_positions.hpp"
#include "attcal/io/position_csv.hpp"
#include "attcal/io/rtklib_pos.hpp"
#include "attcal/trial/epoch_assembly.hpp"
#include "attcal/trial/raw_gnss.hpp"
#include "trial_steps.hpp"

namespace attcal::trial {

io::PositionReadOptions position_read_options(const io::GnssSection& gnss) {
  io::PositionReadOptions options;
  options.sigma_floor_m = gnss.sigma_floor_m;
  if (gnss.date) {
    options.has_date = true;
    options.year = gnss.date->year;
    options.month = gnss.date->month;
    options.day = gnss.date->day;
  }
  return options;
}

namespace {

io::PositionLog read_positions(const std::string& path, const io::GnssSection& gnss) {
  const io::PositionReadOptions options = position_read_options(gnss);
  switch (gnss.format) {
    case io::GnssFormat::rtklib_pos: return io::read_rtklib_pos(path, options);
    case io::GnssFormat::nmea: return io::read_nmea_positions(path, options);
    case io::GnssFormat::csv: return io::read_position_csv(path, options);
    case io::GnssFormat::rinex: break;  // no position file: run_raw_attitude
  }
  return {};
}

}  // namespace

namespace detail {

void count_epoch(AttitudeRun& run, const attitude::EpochAttitude& e, std::size_t number) {
  if (e.solved) {
    ++run.solved;
    if (!e.global_test_passed) ++run.global_test_failed;
    if (!e.excluded_antenna.empty()) run.excluded_antennas.add(e.excluded_antenna, number);
  } else {
    run.rejected_epochs.add(e.status, number);
  }
}

void add_epoch(AttitudeRun& run, attitude::EpochAttitude e) {
  count_epoch(run, e, run.epochs.size() + 1);
  run.epochs.push_back(std::move(e));
}

}  // namespace detail

SolveOptions solve_options(const io::Survey& survey) {
  SolveOptions o;
  o.min_quality = survey.gnss.min_quality;
  o.covariance = survey.gnss.covariance;
  o.adjustment.significance = survey.adjustment.significance;
  o.adjustment.outlier_significance = survey.adjustment.outlier_significance;
  o.adjustment.max_iterations = survey.adjustment.max_iterations;
  o.adjustment.max_angle_sd_rad = deg_to_rad(survey.adjustment.max_angle_sd_deg);
  o.exclude_outliers = survey.adjustment.exclude_outliers;
  return o;
}

AntennaGeometry antenna_geometry(const io::Survey& survey) {
  AntennaGeometry g;
  g.survey_sigma_m = survey.sigma_m;
  for (const io::SurveyAntenna& a : survey.antennas) {
    g.names.push_back(a.name);
    g.bf_m.push_back(a.xyz_m);
  }
  return g;
}

AttitudeRun solve_attitude(std::vector<io::PositionLog> positions, const AntennaGeometry& geometry,
                           const SolveOptions& options, double max_time_offset_s,
                           std::shared_ptr<const gnss::BaselineRun> baselines) {
  AttitudeRun run;
  run.geometry = geometry;
  run.positions = std::move(positions);
  run.baselines = std::move(baselines);
  AssembledEpochs assembled = assemble_epochs(run.positions, max_time_offset_s);
  attach_baseline_covariances(assembled, run);
  run.duplicate_records = std::move(assembled.duplicates);
  run.epochs.reserve(assembled.epochs.size());
  for (const GnssEpoch& epoch : assembled.epochs) detail::add_epoch(run, solve_epoch(epoch, geometry, options));
  return run;
}

AttitudeRun run_attitude(const io::Survey& survey) {
  if (survey.gnss.format == io::GnssFormat::rinex) return run_raw_attitude(survey);
  std::vector<io::PositionLog> logs;
  for (const io::SurveyAntenna& a : survey.antennas) logs.push_back(read_positions(a.positions, survey.gnss));
  return solve_attitude(std::move(logs), antenna_geometry(survey), solve_options(survey), survey.gnss.max_time_offset_s);
}

}  // namespace attcal::trial
