// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// A survey with [gnss] format = "rinex": the antennas' raw observations become carrier-phase
/// baselines (gnss/baseline_filter.hpp: all baselines from antenna 1 in one filter, LAMBDA, the
/// rigid-body test against the surveyed antennas), and the baselines become the attitude
/// estimator's observations with their joint covariance.
///
/// The baselines enter the epoch assembly as position records, one per antenna and filter
/// epoch, all at antenna 1's time tag: antenna 1 at its single-point position x_1 (covariance
/// zero: the origin of the baselines), antenna k at x_1 + b_k (the fixed baseline where it was
/// fixed, else the float one) with its own 3x3 block. Quality: antenna 1 fixed; antenna k fixed
/// when its baseline was fixed, else float, so that [gnss] min_quality = "fix" solves the epochs
/// with three or more fixed antennas. The epoch's joint covariance (fixed or float, as the
/// epoch) replaces the blocks in the observations (attach_baseline_covariances). The frame: the
/// local level at x_1 of the epoch; metre-level single-point errors turn it by 0.03 arc seconds.
///
/// Accounting: each antenna's "lines" are the epoch records of its observation file; a record
/// is used when it is in a filter epoch, else counted under gnss::BaselineRunCounts::unused's
/// reason or the reader's (malformed records), with its line.

#include <memory>

#include "attcal/gnss/baseline_filter.hpp"
#include "attcal/io/position_record.hpp"
#include "attcal/io/survey.hpp"
#include "attcal/trial/attitude_run.hpp"
#include "attcal/trial/epoch_assembly.hpp"

namespace attcal::trial {

/// The filter options a survey asks for: [gnss]'s raw-observation keys, and the rigid body from
/// [antennas] (their BF coordinates and sigma_m) unless [gnss] rigid_body = false. Throws
/// InputError naming the survey for a signal code the filter cannot use.
gnss::BaselineFilterOptions baseline_options(const io::Survey& survey);

/// The baselines of a rinex survey (its antennas' observation files, its navigation files),
/// reporting the reading to `progress` (may be empty). Throws InputError for a file that cannot
/// be read.
gnss::BaselineRun survey_baselines(const io::Survey& survey, const gnss::ObservationProgress& progress = {});

/// The position records of `baselines` (one log per antenna of `survey`, survey order; file
/// names from the survey), with the accounting of every epoch record.
std::vector<io::PositionLog> baseline_positions(const gnss::BaselineRun& baselines, const io::Survey& survey);

/// Points every epoch of `epochs` whose antenna-1 record came from run.baselines at the joint
/// covariance of its filter epoch; nothing when the run has no baselines.
void attach_baseline_covariances(AssembledEpochs& epochs, const AttitudeRun& run);

/// run_attitude for a rinex survey: baselines, positions, epochs, attitude; the reading of the
/// observation files reported to `progress` (may be empty).
AttitudeRun run_raw_attitude(const io::Survey& survey, const gnss::ObservationProgress& progress = {});
}  // namespace attcal::trial
