// SPDX-License-Identifier: MIT
#include "attcal/trial/reference_run.hpp"

#include <cmath>
#include <limits>

#include "attcal/calibration/alignment.hpp"
#include "attcal/calibration/gnss_series.hpp"
#include "attcal/core/angle.hpp"
#include "attcal/core/error.hpp"
#include "attcal/time/leap_seconds.hpp"
#include "attcal/trial/trial_run.hpp"

namespace attcal::trial {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double& angle_of(attitude::AttitudeSample& s, int a) { return a == 0 ? s.heading_rad : a == 1 ? s.pitch_rad : s.roll_rad; }

bool has_pitch_or_roll(const attitude::AttitudeSample& s) { return s.has_pitch() || s.has_roll(); }

// Step 2: the samples a log is compared on; heading-only samples beside full ones go to `dropped`.
std::vector<attitude::AttitudeSample> compared_samples(const io::SensorLog& log, RejectionTally& dropped) {
  bool full = false;
  for (const attitude::AttitudeSample& s : log.samples) full = full || has_pitch_or_roll(s);
  std::vector<attitude::AttitudeSample> out;
  out.reserve(log.samples.size());
  for (const attitude::AttitudeSample& s : log.samples) {
    if (full && !has_pitch_or_roll(s)) {
      dropped.add(kHeadingOnlyBesideFull, s.line);
    } else {
      out.push_back(s);
    }
  }
  return out;
}

std::array<bool, 3> carried(std::span<const attitude::AttitudeSample> samples) {
  std::array<bool, 3> c{};
  for (const attitude::AttitudeSample& s : samples) {
    c[0] = c[0] || s.has_heading();
    c[1] = c[1] || s.has_pitch();
    c[2] = c[2] || s.has_roll();
  }
  return c;
}

// Step 3 and the time scale of step 1: angles not compared removed, stamps on GPST shifted by
// `shift_s`.
void prepare(std::vector<attitude::AttitudeSample>& samples, const AngleCoverage& angles, double shift_s) {
  for (attitude::AttitudeSample& s : samples) {
    s.time = to_gpst(s.time).plus_seconds(shift_s);
    for (int a = 0; a < 3; ++a) {
      if (!angles.compared(a)) angle_of(s, a) = kNaN;
    }
  }
}

std::string angle_list(const std::array<bool, 3>& c) {
  std::string s;
  for (int a = 0; a < 3; ++a) {
    if (c[a]) s += (s.empty() ? "" : ", ") + std::string(AngleCoverage::name(a));
  }
  return s.empty() ? "no angle" : s;
}

report::InputAccount input_account(std::string role, const io::SensorLog& log, const RejectionTally& dropped) {
  report::InputAccount a;
  a.role = std::move(role);
  a.file = log.source;
  a.lines = log.lines_read;
  a.used = log.lines_used - dropped.total();
  a.rejected = log.rejected;
  a.rejected.merge(dropped);
  a.unchecked = log.unchecked;
  return a;
}

// A log read block by block (io::SensorStream): its samples, without the file's text in memory.
io::SensorLog read_log(const std::string& path, const io::SensorReadOptions& options) {
  io::SensorStream stream(path, options);
  std::vector<attitude::AttitudeSample> samples;
  while (stream.read(samples)) {
  }
  io::SensorLog log = stream.finish();
  log.samples = std::move(samples);
  return log;
}

}  // namespace

std::string_view AngleCoverage::name(int angle) { return angle == 0 ? "heading" : angle == 1 ? "pitch" : "roll"; }

std::string AngleCoverage::why_not(int angle) const {
  if (compared(angle)) return {};
  const std::string n(name(angle));
  if (!sensor[angle] && !reference[angle]) return "neither log has " + n;
  return sensor[angle] ? "the reference has no " + n : "the sensor has no " + n;
}

ReferenceRun compare_with_reference(io::SensorLog sensor, io::SensorLog reference, const io::SensorSection& sensor_options,
                                    const io::SensorSection& reference_options) {
  ReferenceRun run;
  run.sensor = std::move(sensor);
  run.reference = std::move(reference);

  RejectionTally sensor_dropped, reference_dropped;
  std::vector<attitude::AttitudeSample> samples = compared_samples(run.sensor, sensor_dropped);
  std::vector<attitude::AttitudeSample> epochs = compared_samples(run.reference, reference_dropped);
  run.angles.sensor = carried(samples);
  run.angles.reference = carried(epochs);
  if (epochs.empty()) throw InputError(run.reference.source, 0, "the reference log has no attitude sample");
  if (!run.angles.compared(0) && !run.angles.compared(1) && !run.angles.compared(2)) {
    throw InputError(run.reference.source, 0,
                     "nothing to compare: the sensor gives " + angle_list(run.angles.sensor) + ", the reference " +
                         angle_list(run.angles.reference));
  }
  prepare(samples, run.angles, 0.0);
  prepare(epochs, run.angles, -reference_options.latency_s);

  // Step 4: the reference's samples as the epochs, strictly increasing.
  calibration::GnssSeries series;
  std::vector<std::size_t> epoch_line;
  for (const attitude::AttitudeSample& e : epochs) {
    if (!series.time.empty() && !earlier(series.time.back(), e.time)) {
      reference_dropped.add(calibration::kTimeNotIncreasing, e.line);
      continue;
    }
    series.time.push_back(e.time);
    series.attitude.push_back({e.heading_rad, e.pitch_rad, e.roll_rad});
    epoch_line.push_back(e.line);
  }
  calibration::AlignOptions align_options;
  align_options.max_gap_s = sensor_options.max_gap_s;
  align_options.latency_s = sensor_options.latency_s;
  const calibration::Alignment alignment = calibration::align(series.time, samples, align_options);

  // Step 5.
  calibration::ComparisonAccumulator acc({arcsec_to_rad(sensor_options.nominal_heading_arcsec),
                                          arcsec_to_rad(sensor_options.nominal_pitch_arcsec),
                                          arcsec_to_rad(sensor_options.nominal_roll_arcsec)});
  for (std::size_t k = 0; k < series.size(); ++k) {
    acc.add(series.attitude[k], {}, alignment.at_epoch[k]);
    if (alignment.at_epoch[k]) run.compared.push_back({k, *alignment.at_epoch[k]});
  }
  run.comparison = acc.result();

  run.epochs.reference = series.size();
  run.epochs.compared = run.compared.size();
  // The alignment's examples are 1-based epoch numbers; the run gives the reference's lines.
  run.epochs.rejected.merge(alignment.epochs_unaligned, epoch_line);

  run.sensor_lines = input_account("sensor", run.sensor, sensor_dropped);
  run.sensor_lines.used -= alignment.samples_skipped.total();
  run.sensor_lines.rejected.merge(alignment.samples_skipped);
  run.reference_lines = input_account("reference", run.reference, reference_dropped);

  run.diagnostics = calibration::diagnose_sensor(series, calibration::sensor_angles(samples), align_options, nullptr);
  run.reference_epochs = std::move(series);
  return run;
}

ReferenceRun run_reference(const io::Survey& survey) {
  if (!survey.reference) throw InputError(survey.path, 0, "no [reference] section: nothing to compare the sensor with");
  if (!survey.sensor) throw InputError(survey.path, 0, "no [sensor] section: nothing to compare");
  const io::SensorSection& ref = survey.reference->source;
  io::SensorLog reference = read_log(ref.file, sensor_read_options(ref));
  io::SensorReadOptions options = sensor_read_options(*survey.sensor);
  if (!options.has_date && !reference.samples.empty()) options.date_reference = reference.samples.front().time;
  io::SensorLog sensor = read_log(survey.sensor->file, options);
  ReferenceRun run = compare_with_reference(std::move(sensor), std::move(reference), *survey.sensor, ref);

  if (survey.sensor->format == io::SensorLogFormat::nmea) {
    run.clocks.push_back(io::read_logger_clock(survey.sensor->file, survey.sensor->time_scale));
  }
  if (ref.format == io::SensorLogFormat::nmea) run.clocks.push_back(io::read_logger_clock(ref.file, ref.time_scale));
  for (const std::string& f : survey.reference->clock_files) run.clocks.push_back(io::read_logger_clock(f, ref.time_scale));
  return run;
}

}  // namespace attcal::trial
