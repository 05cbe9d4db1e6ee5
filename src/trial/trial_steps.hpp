// SPDX-License-Identifier: MIT
#pragma once
// The steps of a field check that the whole-file run (compare_sensor) and the streamed one
// (stream_trial) share, so that both give the same results.

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <span>

#include "attcal/attitude/epoch_attitude.hpp"
#include "attcal/attitude/sample.hpp"
#include "attcal/calibration/alignment.hpp"
#include "attcal/calibration/sensor_diagnostics.hpp"
#include "attcal/io/survey.hpp"
#include "attcal/trial/attitude_run.hpp"
#include "attcal/trial/epoch_assembly.hpp"
#include "attcal/trial/solve_epoch.hpp"
#include "attcal/trial/trial_run.hpp"

namespace attcal::trial::detail {

/// Counts an epoch's attitude in the run: solved, failed global test, excluded antenna, or
/// rejected under its status; examples are 1-based epoch numbers, `number` this epoch's.
void count_epoch(AttitudeRun& run, const attitude::EpochAttitude& e, std::size_t number);

/// Appends an epoch's attitude to the run and counts it.
void add_epoch(AttitudeRun& run, attitude::EpochAttitude e);

/// J (survey_sensitivities) of a solved epoch from its final adjustment (FinalAdjustment's
/// survey_sensitivity and antennas, antenna 1 first), mapped onto the columns of `antennas`
/// antennas.
Eigen::MatrixXd epoch_survey_sensitivity(Eigen::MatrixXd j, std::span<const std::size_t> use, std::size_t antennas);

/// J (survey_sensitivities) of solved epoch `e`, from its assembled epoch `g` solved again by
/// solve_epoch with `solve`; an empty matrix where that does not give `e` again (its antennas,
/// the one excluded, its attitude), as with options other than the run's.
Eigen::MatrixXd epoch_survey_sensitivity(const GnssEpoch& g, const attitude::EpochAttitude& e,
                                         const AntennaGeometry& geometry, const SolveOptions& solve);

/// Antenna 1's geodetic position as report.html's track draws it
/// (StreamedPositions::antenna1_lat_lon_deg): latitude and longitude, degrees.
Eigen::Vector2d track_point(const geodesy::Geodetic& g);

/// The alignment options of a survey's [sensor] section.
calibration::AlignOptions align_options(const io::SensorSection& options);

/// Tables 2 and 3 formed a solved epoch at a time, in the solved epochs' order, as the alignment
/// settles them, with the compared epochs kept (TrialRun::comparison, TrialRun::compared).
class EpochComparison {
 public:
  /// The nominal accuracies of the survey's [sensor] section.
  explicit EpochComparison(const io::SensorSection& options);
  /// Room for `epochs` compared epochs (no effect on the result).
  void reserve(std::size_t epochs) { compared_.reserve(epochs); }
  /// Solved epoch i of `solved`, the next in order, and the sensor aligned to it (nullopt where
  /// not aligned).
  void add(const SolvedEpochs& solved, std::size_t i, const std::optional<calibration::AlignedSample>& sensor);
  /// Moves the comparison and the compared epochs into `run`.
  void finish_into(TrialRun& run);

 private:
  calibration::ComparisonAccumulator acc_;
  std::vector<calibration::ComparedEpoch> compared_;
};

/// The rest of a field check once run.attitude, run.solved, run.sensor, run.comparison and
/// run.compared are set (EpochComparison) and the sensor (on GPST, `samples`) is aligned to the
/// solved epochs (`alignment`'s tallies): the accounting, the diagnostics (`propagation` may be
/// nullptr), the bins with `speed` (per solved epoch, m/s, NaN where unknown, or empty; released
/// when the bins are done) and the soundings; `samples` are released by the diagnostics
/// (diagnose_sensor). `compared` (when given) is called with run.differences() once the
/// latency and the correction uncertainty are done and their vectors released, before the
/// misalignment (StreamOptions::compared).
void complete_comparison(TrialRun& run, calibration::SampleStore samples,
                         const calibration::Alignment& alignment, const calibration::SurveyPropagation* propagation,
                         std::vector<double> speed, const io::SensorSection& options,
                         const io::SoundingsSection& soundings,
                         const std::function<void(const calibration::Differences&)>& compared = {});

}  // namespace attcal::trial::detail
