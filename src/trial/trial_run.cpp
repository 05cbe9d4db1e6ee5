// SPDX-License-Identifier: MIT
#include "attcal/trial/trial_run.hpp"

#include "attcal/core/angle.hpp"
#include "attcal/core/error.hpp"
#include "attcal/time/leap_seconds.hpp"
#include "attcal/trial/accounting.hpp"
#include "attcal/trial/epoch_assembly.hpp"
#include "attcal/trial/raw_gnss.hpp"
#include "trial_steps.hpp"

#include <algorithm>
#include <cmath>
#include <future>

namespace attcal::trial {

io::SensorReadOptions sensor_read_options(const io::SensorSection& s) {
  io::SensorReadOptions o;
  switch (s.format) {
    case io::SensorLogFormat::nmea: o.format = io::SensorFormat::nmea; break;
    case io::SensorLogFormat::tss1: o.format = io::SensorFormat::tss1; break;
    case io::SensorLogFormat::csv: o.format = io::SensorFormat::csv; break;
  }
  o.time_scale = s.time_scale;
  switch (s.time_source) {
    case io::SensorTimeSource::automatic: o.time_source = io::TimeSource::automatic; break;
    case io::SensorTimeSource::sentence: o.time_source = io::TimeSource::sentence; break;
    case io::SensorTimeSource::logger: o.time_source = io::TimeSource::logger; break;
  }
  if (s.date) {
    o.has_date = true;
    o.year = s.date->year;
    o.month = s.date->month;
    o.day = s.date->day;
  }
  o.convention.flip_heading = s.flip_heading;
  o.convention.flip_pitch = s.flip_pitch;
  o.convention.flip_roll = s.flip_roll;
  o.convention.heading_offset_rad = deg_to_rad(s.heading_offset_deg);
  o.convention.roll = s.roll_definition == io::SensorRoll::tss ? io::RollDefinition::tss : io::RollDefinition::euler;
  return o;
}

void SolvedEpochs::add(const attitude::EpochAttitude& e, std::size_t n) {
  series.time.push_back(e.time);
  series.attitude.push_back(e.attitude);
  sd_rad.push_back(e.sd_rad());
  number.push_back(n);
}

void SolvedEpochs::reserve(std::size_t epochs) {
  series.time.reserve(epochs);
  series.attitude.reserve(epochs);
  sd_rad.reserve(epochs);
  number.reserve(epochs);
}

namespace detail {

Eigen::MatrixXd epoch_survey_sensitivity(Eigen::MatrixXd j, std::span<const std::size_t> use, std::size_t antennas) {
  if (use.size() == antennas) return j;  // every antenna, in order: the columns are those of j
  Eigen::MatrixXd full = Eigen::MatrixXd::Zero(3, static_cast<Eigen::Index>(3 * (antennas - 1)));
  for (std::size_t p = 1; p < use.size(); ++p) {
    full.middleCols(static_cast<Eigen::Index>(3 * (use[p] - 1)), 3) = j.middleCols(static_cast<Eigen::Index>(3 * (p - 1)), 3);
  }
  return full;
}

Eigen::MatrixXd epoch_survey_sensitivity(const GnssEpoch& g, const attitude::EpochAttitude& e,
                                         const AntennaGeometry& geometry, const SolveOptions& solve) {
  FinalAdjustment adjusted;
  const attitude::EpochAttitude again = solve_epoch(g, geometry, solve, &adjusted);
  // Options other than the run's could solve it otherwise: then its J is not e's.
  if (!again.solved || again.antennas != e.antennas || again.excluded_antenna != e.excluded_antenna ||
      again.attitude != e.attitude) {
    return {};
  }
  return epoch_survey_sensitivity(std::move(adjusted.survey_sensitivity), adjusted.antennas, geometry.bf_m.size());
}

calibration::AlignOptions align_options(const io::SensorSection& options) {
  calibration::AlignOptions a;
  a.max_gap_s = options.max_gap_s;
  a.latency_s = options.latency_s;
  return a;
}

EpochComparison::EpochComparison(const io::SensorSection& options)
    : acc_({arcsec_to_rad(options.nominal_heading_arcsec), arcsec_to_rad(options.nominal_pitch_arcsec),
            arcsec_to_rad(options.nominal_roll_arcsec)}) {}

void EpochComparison::add(const SolvedEpochs& solved, std::size_t i,
                          const std::optional<calibration::AlignedSample>& sensor) {
  const Eigen::Vector3d& sd = solved.sd_rad[i];
  acc_.add(solved.series.attitude[i], {sd[0], sd[1], sd[2]}, sensor);
  if (sensor) compared_.push_back({i, *sensor});
}

void EpochComparison::finish_into(TrialRun& run) {
  run.comparison = acc_.result();
  run.compared = std::move(compared_);
}

void complete_comparison(TrialRun& run, calibration::SampleStore samples,
                         const calibration::Alignment& alignment, const calibration::SurveyPropagation* propagation,
                         std::vector<double> speed, const io::SensorSection& options,
                         const io::SoundingsSection& soundings,
                         const std::function<void(const calibration::Differences&)>& compared) {
  const calibration::GnssSeries& series = run.solved.series;
  run.epochs = epoch_account(run.attitude);
  run.epochs.compared = run.compared.size();
  // The alignment numbers the solved epochs; the accounting names GNSS epochs.
  run.epochs.rejected.merge(alignment.epochs_unaligned, run.solved.number);

  run.sensor_lines.role = "sensor";
  run.sensor_lines.file = run.sensor.source;
  run.sensor_lines.lines = run.sensor.lines_read;
  run.sensor_lines.used = run.sensor.lines_used - alignment.samples_skipped.total();
  run.sensor_lines.rejected = run.sensor.rejected;
  run.sensor_lines.rejected.merge(alignment.samples_skipped);
  run.sensor_lines.unchecked = run.sensor.unchecked;

  // The bins and the diagnostics are independent: the bins on a second thread, with the speeds,
  // which nothing else needs.
  std::future<calibration::ErrorBins> bins = std::async(std::launch::async, [&run, &series, speed = std::move(speed)] {
    return calibration::bin_errors(run.differences(), series, speed, {},
                                   speed.empty() ? std::string()
                                                 : "antenna 1 positions (" + run.attitude.positions.front().source +
                                                       "), central differences, horizontal in ENU");
  });
  // The bins end before the misalignment begins: its vectors and theirs are the largest of the
  // step. Work on the compared epochs may start beside them then, past the latency's peak.
  run.diagnostics = calibration::diagnose_sensor(series, std::move(samples), align_options(options), propagation, [&] {
    if (compared) compared(run.differences());
    run.bins = bins.get();
  });
  calibration::SoundingGeometry geometry;
  geometry.depth_m = soundings.depth_m;
  geometry.beam_angle_rad = deg_to_rad(soundings.beam_angle_deg);
  run.soundings = calibration::assess_soundings(geometry, run.comparison, run.diagnostics.uncertainty);
}

}  // namespace detail

std::vector<Eigen::MatrixXd> survey_sensitivities(const AttitudeRun& run, const SurveyErrorModel& model) {
  std::vector<Eigen::MatrixXd> out;
  AssembledEpochs assembled = assemble_epochs(run.positions, model.max_time_offset_s);
  attach_baseline_covariances(assembled, run);
  const bool rebuildable = assembled.epochs.size() == run.epochs.size();
  for (std::size_t i = 0; i < run.epochs.size(); ++i) {
    const attitude::EpochAttitude& e = run.epochs[i];
    if (!e.solved) continue;
    out.push_back(rebuildable ? detail::epoch_survey_sensitivity(assembled.epochs[i], e, run.geometry, model.solve)
                              : Eigen::MatrixXd());
  }
  return out;
}

TrialRun compare_sensor(AttitudeRun attitude, io::SensorLog sensor, const io::SensorSection& options,
                        const std::optional<SurveyErrorModel>& survey_error, const io::SoundingsSection& soundings) {
  TrialRun run;
  run.attitude = std::move(attitude);
  run.sensor = std::move(sensor);

  // The sensor on GPS time, like the GNSS epochs.
  std::vector<attitude::AttitudeSample> samples = run.sensor.samples;
  for (attitude::AttitudeSample& s : samples) s.time = to_gpst(s.time);
  for (std::size_t i = 0; i < run.attitude.epochs.size(); ++i) {
    if (run.attitude.epochs[i].solved) run.solved.add(run.attitude.epochs[i], i + 1);
  }
  const std::vector<Time>& solved_times = run.solved.series.time;
  calibration::Alignment alignment = calibration::align(solved_times, samples, detail::align_options(options));
  {
    detail::EpochComparison comparison(options);
    comparison.reserve(static_cast<std::size_t>(std::count_if(alignment.at_epoch.begin(), alignment.at_epoch.end(),
                                                              [](const auto& a) { return a.has_value(); })));
    for (std::size_t i = 0; i < run.solved.size(); ++i) comparison.add(run.solved, i, alignment.at_epoch[i]);
    comparison.finish_into(run);
    // Compared: what follows needs the alignment's tallies alone.
    std::vector<std::optional<calibration::AlignedSample>>().swap(alignment.at_epoch);
  }
  // What the diagnostics re-align, in the compact form a streamed run keeps.
  calibration::SampleStore angles = calibration::sensor_angles(samples);
  std::vector<attitude::AttitudeSample>().swap(samples);

  std::optional<calibration::SurveyPropagation> propagation;
  if (survey_error) {
    propagation = calibration::SurveyPropagation{survey_sensitivities(run.attitude, *survey_error),
                                                 run.attitude.geometry.survey_sigma_m, std::nullopt};
  }
  const io::PositionQuality speed_quality = survey_error ? survey_error->solve.min_quality : io::PositionQuality::floating;
  std::vector<double> speed =
      run.attitude.positions.empty()
          ? std::vector<double>()
          : vessel_speed_mps(run.attitude.positions.front(), solved_times,
                             survey_error ? survey_error->max_time_offset_s : 0.005, speed_quality);
  detail::complete_comparison(run, std::move(angles), alignment, propagation ? &*propagation : nullptr, std::move(speed), options,
                              soundings);
  return run;
}

TrialRun run_trial(const io::Survey& survey) {
  if (!survey.sensor) throw InputError(survey.path, 0, "no [sensor] section: nothing to compare");
  return run_trial(survey, run_attitude(survey));
}

TrialRun run_trial(const io::Survey& survey, AttitudeRun attitude) {
  if (!survey.sensor) throw InputError(survey.path, 0, "no [sensor] section: nothing to compare");
  io::SensorReadOptions options = sensor_read_options(*survey.sensor);
  // Without a date in the survey, time-of-day sentences are dated from the GNSS data.
  if (!options.has_date && !attitude.epochs.empty()) options.date_reference = attitude.epochs.front().time;
  io::SensorLog sensor = io::read_sensor_log(survey.sensor->file, options);
  return compare_sensor(std::move(attitude), std::move(sensor), *survey.sensor,
                        SurveyErrorModel{solve_options(survey), survey.gnss.max_time_offset_s}, survey.soundings);
}

}  // namespace attcal::trial
