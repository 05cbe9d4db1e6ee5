// SPDX-License-Identifier: MIT
#include "attcal/trial/trial_run.hpp"

#include "attcal/core/angle.hpp"
#include "attcal/core/error.hpp"
#include "attcal/time/leap_seconds.hpp"
#include "attcal/trial/accounting.hpp"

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

TrialRun compare_sensor(AttitudeRun attitude, io::SensorLog sensor, const io::SensorSection& options) {
  TrialRun run;
  run.attitude = std::move(attitude);
  run.sensor = std::move(sensor);

  // The sensor on GPS time, like the GNSS epochs.
  std::vector<attitude::AttitudeSample> samples = run.sensor.samples;
  for (attitude::AttitudeSample& s : samples) s.time = to_gpst(s.time);
  std::vector<Time> solved_times;
  std::vector<const attitude::EpochAttitude*> solved;
  for (const attitude::EpochAttitude& e : run.attitude.epochs) {
    if (!e.solved) continue;
    solved_times.push_back(e.time);
    solved.push_back(&e);
  }
  calibration::AlignOptions align_options;
  align_options.max_gap_s = options.max_gap_s;
  align_options.latency_s = options.latency_s;
  const calibration::Alignment alignment = calibration::align(solved_times, samples, align_options);

  calibration::ComparisonAccumulator acc({arcsec_to_rad(options.nominal_heading_arcsec),
                                          arcsec_to_rad(options.nominal_pitch_arcsec),
                                          arcsec_to_rad(options.nominal_roll_arcsec)});
  for (std::size_t i = 0; i < solved.size(); ++i) {
    const Eigen::Vector3d sd = solved[i]->sd_rad();
    acc.add(solved[i]->attitude, {sd[0], sd[1], sd[2]}, alignment.at_epoch[i]);
  }
  run.comparison = acc.result();
  run.differences = acc.differences();

  run.epochs = epoch_account(run.attitude);
  run.epochs.compared = run.differences.size();
  run.epochs.rejected.merge(alignment.epochs_unaligned);

  run.sensor_lines.role = "sensor";
  run.sensor_lines.file = run.sensor.source;
  run.sensor_lines.lines = run.sensor.lines_read;
  run.sensor_lines.used = run.sensor.lines_used - alignment.samples_skipped.total();
  run.sensor_lines.rejected = run.sensor.rejected;
  run.sensor_lines.rejected.merge(alignment.samples_skipped);
  run.sensor_lines.unchecked = run.sensor.unchecked;
  return run;
}

TrialRun run_trial(const io::Survey& survey) {
  if (!survey.sensor) throw InputError(survey.path, 0, "no [sensor] section: nothing to compare");
  AttitudeRun attitude = run_attitude(survey);
  io::SensorReadOptions options = sensor_read_options(*survey.sensor);
  // Without a date in the survey, time-of-day sentences are dated from the GNSS data.
  if (!options.has_date && !attitude.epochs.empty()) options.date_reference = attitude.epochs.front().time;
  io::SensorLog sensor = io::read_sensor_log(survey.sensor->file, options);
  return compare_sensor(std::move(attitude), std::move(sensor), *survey.sensor);
}

}  // namespace attcal::trial
