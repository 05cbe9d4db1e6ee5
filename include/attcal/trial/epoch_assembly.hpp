// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Epoch assembly: the antennas' position records matched by time. Records of all antennas are
/// merged in time order; an epoch opens at the earliest unassigned record and takes every
/// antenna's record within max_time_offset_s of it. A second record of the same antenna inside
/// one epoch is counted as a duplicate, never silently dropped.

#include <Eigen/Core>
#include <cstddef>
#include <span>
#include <vector>

#include "attcal/core/tally.hpp"
#include "attcal/io/position_record.hpp"
#include "attcal/time/time.hpp"

namespace attcal::trial {

struct GnssEpoch {
  /// GPST: antenna 1's record time when it is present, else the epoch's earliest record.
  Time time;
  /// One entry per antenna (survey order): its record in this epoch, or nullptr.
  std::vector<const io::PositionRecord*> antenna;
  /// Raw GNSS (trial/raw_gnss.hpp): the joint covariance of the baselines x_k - x_1 of antennas
  /// 2..N from the carrier-phase filter (ECEF, m^2, 3(N-1) square, survey order), which the
  /// observations use instead of the records' own covariances; nullptr for position files.
  const Eigen::MatrixXd* baseline_covariance_ecef_m2 = nullptr;
};

struct AssembledEpochs {
  std::vector<GnssEpoch> epochs;  ///< in time order
  /// Per antenna: records not used because another record of that antenna fell in the same
  /// epoch ("duplicate epoch"), with their lines.
  std::vector<RejectionTally> duplicates;
};

/// Matches the antennas' records (one log per antenna, survey order; each log's records on
/// GPST) into epochs. max_time_offset_s >= 0, seconds.
AssembledEpochs assemble_epochs(std::span<const io::PositionLog> logs, double max_time_offset_s);

}  // namespace attcal::trial
