// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// A whole field check (design.md data flow): positions -> attitude -> the sensor's log on GPS
/// time -> alignment at the GNSS epochs -> comparison (the paper's Tables 2 and 3), with the
/// accounting of every epoch and line.

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "attcal/calibration/alignment.hpp"
#include "attcal/calibration/comparison.hpp"
#include "attcal/calibration/error_bins.hpp"
#include "attcal/calibration/gnss_series.hpp"
#include "attcal/calibration/sensor_diagnostics.hpp"
#include "attcal/calibration/sounding_uncertainty.hpp"
#include "attcal/io/sensor_log.hpp"
#include "attcal/io/survey.hpp"
#include "attcal/report/summary.hpp"
#include "attcal/trial/attitude_run.hpp"
#include "attcal/trial/solve_epoch.hpp"
#include "attcal/trial/vessel_speed.hpp"

namespace attcal::trial {

/// What a field check keeps of its solved GNSS epochs for the comparison, the diagnostics and
/// report.html, in time order: also what is left of them where a streamed run handed the epochs
/// themselves on (AttitudeRun::epochs_handed_on).
struct SolvedEpochs {
  calibration::GnssSeries series;       ///< GPST, marine attitude, radians
  std::vector<Eigen::Vector3d> sd_rad;  ///< a-priori standard deviations of heading, pitch, roll, radians
  std::vector<std::size_t> number;      ///< 1-based among all the GNSS epochs

  /// Appends solved epoch `e`, the run's epoch `number`.
  void add(const attitude::EpochAttitude& e, std::size_t number);
  void reserve(std::size_t epochs);
  std::size_t size() const { return number.size(); }
};

struct TrialRun {
  AttitudeRun attitude;
  SolvedEpochs solved;
  io::SensorLog sensor;  ///< as read; sample times on the sensor's own scale
  /// A streamed run (trial_stream.hpp), whose sensor log keeps its accounting without its
  /// samples: how many there were and their first and last times, on the sensor's own scale.
  std::optional<RecordSpan> sensor_samples;
  calibration::Comparison comparison;
  /// One per compared epoch, in time order, indexing solved.series.
  std::vector<calibration::ComparedEpoch> compared;
  /// The compared epochs with both attitudes and their differences (a view of solved and compared).
  calibration::Differences differences() const { return {solved.series, compared}; }
  /// gnss == compared + rejected.total(): solved epochs the sensor did not cover are counted
  /// under the alignment's reason.
  report::EpochAccount epochs;
  /// lines == used + rejected.total(); samples the alignment skipped are moved to rejected.
  report::InputAccount sensor_lines;
  /// Latency, mounting misalignment and correction uncertainty (calibration/sensor_diagnostics.hpp),
  /// over the solved epochs (GPST) and the sensor on GPST.
  calibration::SensorDiagnostics diagnostics;
  /// The differences binned against heading, turn rate, speed over ground (vessel_speed_mps) and
  /// |roll|, |pitch| (calibration/error_bins.hpp).
  calibration::ErrorBins bins;
  /// The sensor's errors propagated to a sounding against IHO S-44 (calibration/sounding_uncertainty.hpp),
  /// at the survey's [soundings] depth and beam angle.
  calibration::SoundingAssessment soundings;
  /// comparison.csv was written while the diagnostics ran (stream_trial_into, outputs.hpp), so
  /// write_trial_outputs leaves it.
  bool comparison_csv_written = false;
};

/// What compare_sensor needs to propagate the BF survey error into the corrections (the
/// systematic part of correction_uncertainty.hpp): the estimator settings the attitude run was
/// solved with, to solve each solved epoch again exactly as it was solved.
struct SurveyErrorModel {
  SolveOptions solve;
  double max_time_offset_s = 0.005;  ///< the survey's gnss.max_time_offset_s, s
};

/// The reader options a survey's [sensor] section asks for.
io::SensorReadOptions sensor_read_options(const io::SensorSection& sensor);

/// Runs the survey end to end. Time-of-day sentences on untagged lines take the survey's
/// sensor date, or else the day of the first GNSS epoch (within 12 h). Throws InputError when the survey has no [sensor] section or an
/// input cannot be read at all.
TrialRun run_trial(const io::Survey& survey);
/// The same from the survey's attitude run, already solved (run_attitude's).
TrialRun run_trial(const io::Survey& survey, AttitudeRun attitude);

/// Compares a sensor log already read with an attitude run (the library entry point under
/// run_trial, also for logs that come from elsewhere). Without `survey_error` the systematic
/// part of the correction uncertainty is unknown (NaN).
TrialRun compare_sensor(AttitudeRun attitude, io::SensorLog sensor, const io::SensorSection& options,
                        const std::optional<SurveyErrorModel>& survey_error = std::nullopt,
                        const io::SoundingsSection& soundings = {});

/// Per solved epoch of `run` (in order), J = d(marine attitude)/d(BF coordinates of antennas
/// 2..n), rad/m (calibration::survey_sensitivity), mapped onto all antennas but the first, from
/// each epoch's adjustment done again from its position records; an empty matrix where the epoch
/// cannot be rebuilt. Needs the run's epochs and position records (a whole-file run's): none for
/// a run that handed its epochs on.
std::vector<Eigen::MatrixXd> survey_sensitivities(const AttitudeRun& run, const SurveyErrorModel& model);

}  // namespace attcal::trial
